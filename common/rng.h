// Seeded random numbers. One scenario seed drives everything; every component draws
// from its own named stream, so adding draws in one component never shifts another.
// The generators and the conversions to doubles and integers are written out here
// (not taken from <random>) so the bits are the same with every standard library.
#pragma once

#include <cstdint>
#include <string_view>

namespace skyroute {

// SplitMix64 step (Steele, Lea, Flood 2014): used to expand seeds.
std::uint64_t splitMix64(std::uint64_t& state);

// FNV-1a hash of a stream name, so streams are chosen by readable names.
std::uint64_t hashName(std::string_view name);

// xoshiro256** 1.0 (Blackman and Vigna): fast, 256-bit state, statistically solid.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  // The stream `name` of scenario seed `seed`.
  Rng(std::uint64_t seed, std::string_view name);

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire 2019).
  std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = (next() >> 32) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        m = (next() >> 32) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace skyroute
