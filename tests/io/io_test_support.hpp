#pragma once
// Shared by the writer tests: a fresh scratch directory per test and deterministic random data.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "common/vec3.hpp"

namespace rw::test {

// An empty directory under the build tree named after the running test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(RW_BINARY_DIR) / "tests" / "io" /
                                    "scratch" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Values of very different magnitudes and signs, so a lost digit or a swapped array shows.
inline std::vector<double> random_values(std::size_t n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 12);
  std::vector<double> v(n);
  for (double& x : v) x = std::ldexp(mantissa(gen), exponent(gen));
  return v;
}

inline std::vector<Vec3> random_vectors(std::size_t n, unsigned seed) {
  const std::vector<double> v = random_values(3 * n, seed);
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
  return out;
}

inline std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

}  // namespace rw::test
