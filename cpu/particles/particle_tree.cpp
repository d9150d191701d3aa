#include "cpu/particles/particle_tree.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "common/vortex_multipole.hpp"
#include "cpu/particles/far_nodes.hpp"
#include "cpu/particles/morton_order.hpp"

namespace rw::particles::cpu {
namespace {

constexpr std::size_t kGroup = 32;  // targets per traversal
// The Gaussian kernel's expansion is the singular one: it is used where every core is below this
// share of theta d, so at least (1 - theta) / (0.2 theta) cores from the nearest particle (9.3 at
// theta 0.35), where the Gaussian differs from 1/r^3 by less than exp(-9.3^2 / 2) ~ 1e-19.
constexpr float kGaussianCoreShare = 0.2f;

struct Node {
  Vec3f centre;
  float radius = 0.0f;  // centre to the farthest particle, m
  float weight = 0.0f;  // sum |alpha|, the weights of the centre and of core2
  float core2 = 0.0f;   // |alpha|-weighted mean square core, the expansion's, m^2
  float core2_min = 0.0f, core2_max = 0.0f;  // m^2
  ClusterMoments<float> moments;
  std::uint32_t begin = 0, end = 0;  // range of sorted sources
  std::uint32_t first_child = 0;
  std::uint32_t children = 0;  // 0: a leaf
};

class Octree {
 public:
  Octree(const SourceArrays& s, int leaf_size) : m_leaf(std::size_t(leaf_size)) {
    std::vector<std::uint64_t> keys;
    const std::vector<std::uint32_t> order = morton_order(s.x, s.y, s.z, s.count, keys);
    const float* in[7] = {s.x, s.y, s.z, s.alpha_x, s.alpha_y, s.alpha_z, s.sigma};
    for (int f = 0; f < 7; ++f) {
      m_sorted[f].resize(s.count);
      for (std::size_t i = 0; i < s.count; ++i) m_sorted[f][i] = in[f][order[i]];
    }
    m_nodes.reserve(2 * s.count / m_leaf + 64);
    m_nodes.emplace_back();
    build(0, 0, std::uint32_t(s.count), 0, keys);
  }

  const std::vector<Node>& nodes() const { return m_nodes; }
  const float* field(int f) const { return m_sorted[f].data(); }

 private:
  void build(std::size_t index, std::uint32_t begin, std::uint32_t end, int level,
             const std::vector<std::uint64_t>& keys) {
    m_nodes[index].begin = begin;
    m_nodes[index].end = end;
    if (end - begin > m_leaf && level < kMortonBits) {
      // The sorted keys put the octants of this cube in order: split at each change of the
      // level's three bits.
      const int shift = 3 * (kMortonBits - 1 - level);
      std::array<std::uint32_t, 9> cut{};
      std::size_t parts = 0;
      cut[0] = begin;
      for (std::uint32_t i = begin + 1; i < end; ++i)
        if (((keys[i] >> shift) & 7) != ((keys[i - 1] >> shift) & 7)) cut[++parts] = i;
      cut[++parts] = end;
      if (parts > 1) {
        const auto first = std::uint32_t(m_nodes.size());
        m_nodes.resize(m_nodes.size() + parts);
        m_nodes[index].first_child = first;
        m_nodes[index].children = std::uint32_t(parts);
        for (std::size_t c = 0; c < parts; ++c)
          build(first + c, cut[c], cut[c + 1], level + 1, keys);
        summarise_parent(m_nodes[index]);
        return;
      }
      if (level + 1 < kMortonBits) {  // all in one octant: descend without a node of its own
        build(index, begin, end, level + 1, keys);
        return;
      }
    }
    summarise_leaf(m_nodes[index]);
  }

  void summarise_leaf(Node& n) const {
    Vec3f c{};
    float w = 0.0f;
    for (std::uint32_t p = n.begin; p < n.end; ++p) {
      const float a = norm(alpha(p));
      c += a * position(p);
      w += a;
    }
    if (w > 0.0f) {
      c = c / w;
    } else {
      for (std::uint32_t p = n.begin; p < n.end; ++p) c += position(p);
      c = c / float(n.end - n.begin);
    }
    n.centre = c;
    n.weight = w;
    n.core2_min = n.core2_max = core2(n.begin);
    for (std::uint32_t p = n.begin; p < n.end; ++p) {
      const Vec3f d = position(p) - c;
      add_to_moments(d, alpha(p), n.moments);
      n.radius = std::max(n.radius, norm(d));
      n.core2 += (w > 0.0f ? norm(alpha(p)) / w : 1.0f / float(n.end - n.begin)) * core2(p);
      n.core2_min = std::min(n.core2_min, core2(p));
      n.core2_max = std::max(n.core2_max, core2(p));
    }
  }

  void summarise_parent(Node& n) const {
    Vec3f c{};
    float w = 0.0f;
    for (std::uint32_t k = 0; k < n.children; ++k) {
      const Node& ch = m_nodes[n.first_child + k];
      c += ch.weight * ch.centre;
      w += ch.weight;
    }
    if (w > 0.0f) {
      c = c / w;
    } else {
      for (std::uint32_t k = 0; k < n.children; ++k) c += m_nodes[n.first_child + k].centre;
      c = c / float(n.children);
    }
    n.centre = c;
    n.weight = w;
    n.core2_min = m_nodes[n.first_child].core2_min;
    n.core2_max = m_nodes[n.first_child].core2_max;
    for (std::uint32_t k = 0; k < n.children; ++k) {
      const Node& ch = m_nodes[n.first_child + k];
      add_shifted_moments(ch.moments, ch.centre - c, n.moments);
      n.radius = std::max(n.radius, norm(ch.centre - c) + ch.radius);
      n.core2 += (w > 0.0f ? ch.weight / w : 1.0f / float(n.children)) * ch.core2;
      n.core2_min = std::min(n.core2_min, ch.core2_min);
      n.core2_max = std::max(n.core2_max, ch.core2_max);
    }
  }

  Vec3f position(std::uint32_t p) const { return {m_sorted[0][p], m_sorted[1][p], m_sorted[2][p]}; }
  Vec3f alpha(std::uint32_t p) const { return {m_sorted[3][p], m_sorted[4][p], m_sorted[5][p]}; }
  float core2(std::uint32_t p) const { return m_sorted[6][p] * m_sorted[6][p]; }

  std::size_t m_leaf;
  std::array<std::vector<float>, 7> m_sorted;
  std::vector<Node> m_nodes;
};

// One thread's gathered near sources and far nodes for a target group, and the group's results.
struct Workspace {
  std::array<std::vector<float>, 7> near;
  FarNodes far;
  std::array<float, kGroup> tx, ty, tz, tax, tay, taz;
  std::array<std::array<float, kGroup>, 15> res;  // u v w, dalpha x y z, grad 9
};

bool wants_gradient(PairMode m) { return m != PairMode::velocity; }

// Whether the expansion's one core stands for the node's cores at distance d (particle_tree.hpp).
bool cores_far(Kernel kernel, const Node& n, float d, float theta) {
  const float reach2 = theta * d * theta * d;
  if (kernel == Kernel::winckelmans_leonard) return n.core2_max - n.core2_min <= reach2;
  return n.core2_max <= kGaussianCoreShare * kGaussianCoreShare * reach2;
}

// Adds the far nodes' expansions at target k of the group to its results, in the mode's form.
void add_far_field(PairMode mode, Workspace& ws, std::size_t k) {
  const float x = ws.tx[k], y = ws.ty[k], z = ws.tz[k];
  float g[9] = {};
  const Vec3f u = far_velocity(ws.far, x, y, z);
  if (wants_gradient(mode)) far_gradient(ws.far, x, y, z, g);
  ws.res[0][k] += u.x;
  ws.res[1][k] += u.y;
  ws.res[2][k] += u.z;
  const float at[3] = {ws.tax[k], ws.tay[k], ws.taz[k]};
  if (mode == PairMode::transposed || mode == PairMode::classical) {
    for (int i = 0; i < 3; ++i) {
      float s = 0.0f;
      for (int j = 0; j < 3; ++j)
        s += at[j] * (mode == PairMode::transposed ? g[3 * j + i] : g[3 * i + j]);
      ws.res[3 + i][k] += s;
    }
  } else if (mode == PairMode::gradient) {
    for (int q = 0; q < 9; ++q) ws.res[6 + q][k] += g[q];
  }
}

// Copies group [b, b + m) of the sorted targets into the workspace; returns its centre and radius.
std::pair<Vec3f, float> load_group(const TargetArrays& targets,
                                   const std::vector<std::uint32_t>& order, std::size_t b,
                                   std::size_t m, Workspace& ws) {
  const bool has_alpha = targets.alpha_x != nullptr;
  Vec3f c{};
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t t = order[b + k];
    ws.tx[k] = targets.x[t];
    ws.ty[k] = targets.y[t];
    ws.tz[k] = targets.z[t];
    ws.tax[k] = has_alpha ? targets.alpha_x[t] : 0.0f;
    ws.tay[k] = has_alpha ? targets.alpha_y[t] : 0.0f;
    ws.taz[k] = has_alpha ? targets.alpha_z[t] : 0.0f;
    c += Vec3f{ws.tx[k], ws.ty[k], ws.tz[k]};
  }
  c = c / float(m);
  float radius = 0.0f;
  for (std::size_t k = 0; k < m; ++k)
    radius = std::max(radius, norm(Vec3f{ws.tx[k], ws.ty[k], ws.tz[k]} - c));
  return {c, radius};
}

// Walks the tree for a group (centre c, radius): far nodes into ws.far, the particles of near
// leaves gathered into ws.near.
void walk_tree(const Octree& tree, Kernel kernel, float theta, Vec3f c, float radius, Workspace& ws,
               std::vector<std::uint32_t>& stack) {
  for (auto& f : ws.near) f.clear();
  ws.far.clear();
  stack.assign(1, 0u);
  while (!stack.empty()) {
    const Node& n = tree.nodes()[stack.back()];
    stack.pop_back();
    const float d = norm(n.centre - c) - radius;
    if (d > 0.0f && n.radius <= theta * d && cores_far(kernel, n, d, theta)) {
      ws.far.add(n.centre, n.moments, kernel == Kernel::winckelmans_leonard ? n.core2 : 0.0f);
    } else if (n.children == 0) {
      for (int f = 0; f < 7; ++f)
        ws.near[f].insert(ws.near[f].end(), tree.field(f) + n.begin, tree.field(f) + n.end);
    } else {
      for (std::uint32_t k = 0; k < n.children; ++k) stack.push_back(n.first_child + k);
    }
  }
}

// The group's results in the workspace, as the pair loops write them for `mode`.
PairOutputs group_outputs(PairMode mode, Workspace& ws) {
  PairOutputs o{ws.res[0].data(), ws.res[1].data(), ws.res[2].data()};
  if (mode == PairMode::transposed || mode == PairMode::classical) {
    o.dalpha_x = ws.res[3].data();
    o.dalpha_y = ws.res[4].data();
    o.dalpha_z = ws.res[5].data();
  } else if (mode == PairMode::gradient) {
    for (int q = 0; q < 9; ++q) o.grad[q] = ws.res[6 + q].data();
  }
  return o;
}

// Adds the group's results to the targets' outputs.
void store_group(PairMode mode, const std::vector<std::uint32_t>& order, std::size_t b,
                 std::size_t m, const Workspace& ws, const PairOutputs& out) {
  const bool stretching = mode == PairMode::transposed || mode == PairMode::classical;
  for (std::size_t k = 0; k < m; ++k) {
    const std::uint32_t t = order[b + k];
    out.u[t] += ws.res[0][k];
    out.v[t] += ws.res[1][k];
    out.w[t] += ws.res[2][k];
    if (stretching) {
      out.dalpha_x[t] += ws.res[3][k];
      out.dalpha_y[t] += ws.res[4][k];
      out.dalpha_z[t] += ws.res[5][k];
    } else if (mode == PairMode::gradient) {
      for (int q = 0; q < 9; ++q) out.grad[q][t] += ws.res[6 + q][k];
    }
  }
}

}  // namespace

TreeCounts tree_interactions(Kernel kernel, PairMode mode, const SourceArrays& sources,
                             const TargetArrays& targets, const PairOutputs& out,
                             const TreeOptions& options) {
  if (!(options.theta > 0.0 && options.theta < 1.0) || options.leaf_size < 1)
    throw InputError("tree code: theta = " + std::to_string(options.theta) +
                     ", leaf_size = " + std::to_string(options.leaf_size) +
                     ": expected theta in (0, 1) and at least one particle per leaf");
  TreeCounts counts;
  if (targets.count == 0 || sources.count == 0) return counts;
  if (sources.count < kTreeMinSources) {
    pair_interactions(kernel, mode, sources, targets, out);
    counts.near_pairs = double(sources.count) * double(targets.count);
    return counts;
  }
  const Octree tree(sources, options.leaf_size);
  std::vector<std::uint64_t> target_keys;
  const std::vector<std::uint32_t> order =
      morton_order(targets.x, targets.y, targets.z, targets.count, target_keys);
  const auto theta = float(options.theta);
  const std::ptrdiff_t groups = std::ptrdiff_t((targets.count + kGroup - 1) / kGroup);
  double near_pairs = 0.0, far_evaluations = 0.0;

#pragma omp parallel reduction(+ : near_pairs, far_evaluations)
  {
    Workspace ws;
    std::vector<std::uint32_t> stack;
#pragma omp for schedule(dynamic, 4)
    for (std::ptrdiff_t gi = 0; gi < groups; ++gi) {
      const std::size_t b = std::size_t(gi) * kGroup;
      const std::size_t m = std::min(kGroup, targets.count - b);
      const auto [centre, radius] = load_group(targets, order, b, m, ws);
      walk_tree(tree, kernel, theta, centre, radius, ws, stack);
      for (auto& r : ws.res) std::fill(r.begin(), r.begin() + std::ptrdiff_t(m), 0.0f);
      const SourceArrays near{ws.near[0].data(), ws.near[1].data(), ws.near[2].data(),
                              ws.near[3].data(), ws.near[4].data(), ws.near[5].data(),
                              ws.near[6].data(), ws.near[0].size()};
      const TargetArrays group{
          ws.tx.data(), ws.ty.data(), ws.tz.data(), ws.tax.data(), ws.tay.data(), ws.taz.data(), m};
      if (near.count > 0)
        pair_interactions_serial(kernel, mode, near, group, group_outputs(mode, ws), 0, m);
      for (std::size_t k = 0; k < m; ++k) add_far_field(mode, ws, k);
      store_group(mode, order, b, m, ws, out);
      near_pairs += double(m) * double(near.count);
      far_evaluations += double(m) * double(ws.far.count);
    }
  }
  counts.near_pairs = near_pairs;
  counts.far_evaluations = far_evaluations;
  return counts;
}

}  // namespace rw::particles::cpu
