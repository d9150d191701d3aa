#pragma once
// Points ordered along a Morton (Z-order) curve over their bounding cube, 21 bits per axis:
// neighbours in the order are neighbours in space. The tree codes sort sources and targets by it.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rw::particles::cpu {

inline constexpr int kMortonBits = 21;  // per axis: 63-bit keys

// The permutation that sorts the points; keys receives the sorted keys.
std::vector<std::uint32_t> morton_order(const float* x, const float* y, const float* z,
                                        std::size_t n, std::vector<std::uint64_t>& keys);

}  // namespace rw::particles::cpu
