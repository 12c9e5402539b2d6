#pragma once
/// The counter-based generator of the Monte Carlo campaigns: Philox4x32-10 (Salmon, Moraes,
/// Dror, Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC'11, 2011). A draw is a pure
/// function of a 128-bit counter and a 64-bit key, with no state carried from one draw to the
/// next: the numbers of sample i are the same whichever thread, process or machine flies it and
/// in whatever order the samples are flown.

#include <array>
#include <cstdint>

namespace simspace::montecarlo {

/// Four 32-bit words: a counter or an output block.
using PhiloxBlock = std::array<std::uint32_t, 4>;
/// Two 32-bit words: the key.
using PhiloxKey = std::array<std::uint32_t, 2>;

/// Philox4x32 with 10 rounds. Each round multiplies words 0 and 2 by M0 = 0xD2511F53 and
/// M1 = 0xCD9E8D57 into 64-bit products (hi, lo) and forms
///   (hi1 ^ c1 ^ k0, lo1, hi0 ^ c3 ^ k1, lo0);
/// the key is bumped by the Weyl constants (0x9E3779B9, 0xBB67AE85) between rounds.
PhiloxBlock philox4x32_10(PhiloxBlock counter, PhiloxKey key) noexcept;

/// A double uniform on the open interval (0, 1) for draw (`seed`, `sample`, `stream`): the
/// counter is (sample low word, sample high word, stream, 0), the key the two words of `seed`,
/// and the 53 high bits b of the first two output words give (b + 1/2) 2^-53, so neither 0 nor
/// 1 occurs. `stream` numbers the independent variates of one sample (a dispersion's index).
double uniform_open(std::uint64_t seed, std::uint64_t sample, std::uint32_t stream) noexcept;

}  // namespace simspace::montecarlo
