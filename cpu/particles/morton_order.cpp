#include "cpu/particles/morton_order.hpp"

#include <algorithm>
#include <numeric>

#include "common/vec3.hpp"

namespace rw::particles::cpu {
namespace {

// The 21 low bits of v spread to every third bit.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

}  // namespace

std::vector<std::uint32_t> morton_order(const float* x, const float* y, const float* z,
                                        std::size_t n, std::vector<std::uint64_t>& keys) {
  Vec3f lo{x[0], y[0], z[0]}, hi = lo;
  for (std::size_t i = 1; i < n; ++i) {
    lo = {std::min(lo.x, x[i]), std::min(lo.y, y[i]), std::min(lo.z, z[i])};
    hi = {std::max(hi.x, x[i]), std::max(hi.y, y[i]), std::max(hi.z, z[i])};
  }
  const float size = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-30f});
  const double scale = double((1u << kMortonBits) - 1) / double(size);
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto q = [&](float v, float o) { return std::uint64_t(double(v - o) * scale); };
    key[i] = spread_bits(q(x[i], lo.x)) | spread_bits(q(y[i], lo.y)) << 1 |
             spread_bits(q(z[i], lo.z)) << 2;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
  keys.resize(n);
  for (std::size_t i = 0; i < n; ++i) keys[i] = key[order[i]];
  return order;
}

}  // namespace rw::particles::cpu
