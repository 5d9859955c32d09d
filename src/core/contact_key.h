#pragma once
// One 64-bit key for a pair of 32-bit numbers, the first in the high half: sorting keys sorts pairs by
// the first, then the second. The one definition of the contact keys (sphere << 32 | other sphere or
// part), of the contact histories keyed by them, and of the impact recorder's clump-pair keys.
#include <cstdint>

namespace spudsim {

constexpr std::uint64_t pair_key(std::uint64_t high, std::uint64_t low) { return (high << 32) | std::uint32_t(low); }
constexpr std::uint32_t key_high(std::uint64_t key) { return std::uint32_t(key >> 32); }
constexpr std::uint32_t key_low(std::uint64_t key) { return std::uint32_t(key); }

static_assert(key_high(pair_key(7, 9)) == 7 && key_low(pair_key(7, 9)) == 9);
static_assert(pair_key(1, 0) > pair_key(0, 0xffffffffu));

}  // namespace spudsim
