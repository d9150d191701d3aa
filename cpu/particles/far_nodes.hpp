#pragma once
// The far clusters a tree code evaluates for one group of targets: each cluster's centre, monopole,
// first moments and expansion core (common/vortex_multipole.hpp), gathered into arrays that the
// vectorised loops read. Used by the particle tree (particle_tree.hpp) and by the blade lattice's
// field on the particles (cpu/panel/segment_clusters.hpp).
#include <array>
#include <cstddef>
#include <vector>

#include "common/vec3.hpp"
#include "common/vortex_multipole.hpp"

namespace rw::particles::cpu {

// Centre 3, A 3, the rows of M 9, the expansion's core squared (0: the singular expansion).
struct FarNodes {
  std::array<std::vector<float>, 16> f;
  std::size_t count = 0;
  void clear() {
    for (auto& v : f) v.clear();
    count = 0;
  }
  void add(const Vec3f& centre, const ClusterMoments<float>& m, float core2) {
    const float v[16] = {centre.x, centre.y, centre.z, m.A.x,    m.A.y,    m.A.z,
                         m.M[0].x, m.M[0].y, m.M[0].z, m.M[1].x, m.M[1].y, m.M[1].z,
                         m.M[2].x, m.M[2].y, m.M[2].z, core2};
    for (int q = 0; q < 16; ++q) f[q].push_back(v[q]);
    ++count;
  }
};

// Velocity of all the clusters at (x, y, z).
Vec3f far_velocity(const FarNodes& far, float x, float y, float z);
// Its gradient, g[3 i + q] = du_i/dx_q.
void far_gradient(const FarNodes& far, float x, float y, float z, float* g);

}  // namespace rw::particles::cpu
