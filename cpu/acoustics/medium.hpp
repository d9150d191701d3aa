#pragma once
// The fluid and the frame the acoustic sources and observers are described in.
//
// Farassat's Formulation 1A holds in the frame where the undisturbed fluid is at rest (the
// "medium frame"). Sources are handed over in the hub frame (non-rotating axes attached to the
// hub, rotation axis +z); the hub moves with a constant velocity through the medium. Both
// classical set-ups reduce to this one description:
//  - flight frame: the hub flies with velocity V through still air; observers either fixed to the
//    ground (medium frame) or carried with the hub;
//  - wind-tunnel frame: hub and microphones fixed in the tunnel, flow U: in the medium frame hub
//    and microphones both move with -U, so V = -U and observers move with the hub.
#include "common/vec3.hpp"

namespace rw::acoustics {

struct Medium {
  double density_kg_m3 = 1.225;
  double sound_speed_m_s = 340.0;
};

struct HubMotion {
  // Velocity of the hub relative to the undisturbed fluid (m/s), medium-frame axes = hub axes.
  Vec3 hub_velocity_m_s{0.0, 0.0, 0.0};
  // True: observer positions are given relative to the hub and travel with it (wind tunnel, or
  // microphones carried by the aircraft). False: observers are fixed in the medium (ground).
  bool observers_move_with_hub = true;
};

// Wind-tunnel frame: hub and microphones fixed, free stream U (m/s) along the tunnel.
inline HubMotion wind_tunnel_frame(const Vec3& free_stream_m_s) {
  return HubMotion{-1.0 * free_stream_m_s, true};
}

// Flight frame: hub velocity V through still air (m/s), observers carried or ground-fixed.
inline HubMotion flight_frame(const Vec3& hub_velocity_m_s, bool observers_move_with_hub) {
  return HubMotion{hub_velocity_m_s, observers_move_with_hub};
}

// Medium-frame velocity of an observer under this motion (m/s).
inline Vec3 observer_velocity(const HubMotion& motion) {
  return motion.observers_move_with_hub ? motion.hub_velocity_m_s : Vec3{0.0, 0.0, 0.0};
}

}  // namespace rw::acoustics
