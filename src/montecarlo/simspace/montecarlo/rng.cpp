#include "simspace/montecarlo/rng.hpp"

namespace simspace::montecarlo {
namespace {

constexpr std::uint32_t k_m0 = 0xD2511F53u;
constexpr std::uint32_t k_m1 = 0xCD9E8D57u;
constexpr std::uint32_t k_w0 = 0x9E3779B9u;
constexpr std::uint32_t k_w1 = 0xBB67AE85u;
constexpr int k_rounds = 10;

PhiloxBlock round(const PhiloxBlock& c, const PhiloxKey& k) noexcept {
  const std::uint64_t p0 = static_cast<std::uint64_t>(k_m0) * c[0];
  const std::uint64_t p1 = static_cast<std::uint64_t>(k_m1) * c[2];
  const auto hi = [](std::uint64_t p) { return static_cast<std::uint32_t>(p >> 32); };
  const auto lo = [](std::uint64_t p) { return static_cast<std::uint32_t>(p); };
  return {hi(p1) ^ c[1] ^ k[0], lo(p1), hi(p0) ^ c[3] ^ k[1], lo(p0)};
}

}  // namespace

PhiloxBlock philox4x32_10(PhiloxBlock counter, PhiloxKey key) noexcept {
  for (int r = 0; r < k_rounds; ++r) {
    if (r > 0) {
      key[0] += k_w0;
      key[1] += k_w1;
    }
    counter = round(counter, key);
  }
  return counter;
}

double uniform_open(std::uint64_t seed, std::uint64_t sample, std::uint32_t stream) noexcept {
  const PhiloxBlock out = philox4x32_10(
      {static_cast<std::uint32_t>(sample), static_cast<std::uint32_t>(sample >> 32), stream, 0u},
      {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
  const std::uint64_t bits = ((static_cast<std::uint64_t>(out[0]) << 32) | out[1]) >> 11;
  constexpr double k_two_pow_minus_53 = 1.0 / 9007199254740992.0;
  return (static_cast<double>(bits) + 0.5) * k_two_pow_minus_53;
}

}  // namespace simspace::montecarlo
