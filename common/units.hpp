#pragma once
// Inside the code everything is SI with angles in radians; files hold angles in degrees.
#include <numbers>

namespace rw {
inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;  // multiply degrees by this to get radians
constexpr double to_rad(double degrees) { return degrees * deg; }
constexpr double to_deg(double radians) { return radians / deg; }
constexpr double rpm_to_rad_s(double rpm) { return rpm * 2.0 * pi / 60.0; }
}  // namespace rw
