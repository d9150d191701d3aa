#include <array>
#include <cstring>
#include <functional>
#include <unordered_map>

#include "cpu/panel/panel_kernels.hpp"

namespace rw::panel {
namespace {

// An undirected edge: the two end points in a fixed order (lexicographic on their bits) and the
// core. Only bitwise-equal points meet: neighbouring rings take their corners from the same nodes.
struct EdgeKey {
  std::array<double, 7> v;
  bool operator==(const EdgeKey& o) const { return std::memcmp(v.data(), o.v.data(), sizeof v) == 0; }
};
struct EdgeHash {
  std::size_t operator()(const EdgeKey& k) const {
    std::size_t h = 1469598103934665603ull;
    for (double d : k.v) {
      std::uint64_t b;
      std::memcpy(&b, &d, sizeof b);
      h = (h ^ b) * 1099511628211ull;
    }
    return h;
  }
};

bool before(const Vec3& a, const Vec3& b) {
  return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
}

}  // namespace

SegmentSet merge_shared_edges(const SegmentSet& in) {
  const SegmentArrays s = in.view();
  struct Net {
    Vec3 a, b;
    double gamma, core;
  };
  std::vector<Net> edges;
  edges.reserve(static_cast<std::size_t>(s.count));
  std::unordered_map<EdgeKey, std::size_t, EdgeHash> index;
  index.reserve(static_cast<std::size_t>(s.count));
  for (int k = 0; k < s.count; ++k) {
    const Vec3 a{s.ax[k], s.ay[k], s.az[k]}, b{s.bx[k], s.by[k], s.bz[k]};
    const bool forward = !before(b, a);
    const Vec3& lo = forward ? a : b;
    const Vec3& hi = forward ? b : a;
    const EdgeKey key{{lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, s.core[k]}};
    const double g = forward ? s.gamma[k] : -s.gamma[k];
    const auto [it, fresh] = index.try_emplace(key, edges.size());
    if (fresh)
      edges.push_back(Net{lo, hi, g, s.core[k]});
    else
      edges[it->second].gamma += g;
  }
  SegmentSet out;
  for (const Net& e : edges)
    if (e.gamma != 0.0) out.add(e.a, e.b, e.gamma, e.core);
  return out;
}

}  // namespace rw::panel
