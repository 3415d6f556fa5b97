#pragma once
// Counter-based randomness: every stream is a pure function of (seed, generation, index, purpose),
// so neither the thread count nor a checkpoint/resume can change which numbers an operator sees.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

namespace genetic {

// What a stream is used for, so two operators of one generation never share numbers.
enum class Stream : std::uint64_t { initialization = 1, selection = 2, variation = 3, replacement = 4, island = 5, restart = 6 };

// xoshiro256** seeded through splitmix64: cheap to construct (one per individual and
// generation), good statistical quality, identical on every platform.
class Random {
 public:
  Random(std::uint64_t seed, std::uint64_t generation, std::uint64_t index, Stream stream) {
    std::uint64_t h = mix(seed);
    h = mix(h ^ generation);
    h = mix(h ^ index);
    h = mix(h ^ static_cast<std::uint64_t>(stream));
    for (auto& s : state_) s = mix(h += 0x9e3779b97f4a7c15ULL);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Uniform integer in [0, n), n > 0.
  std::size_t below(std::size_t n) {
    const auto i = static_cast<std::size_t>(uniform() * static_cast<double>(n));
    return i < n ? i : n - 1;
  }
  // Standard normal by Box-Muller; 1 - u keeps the logarithm finite.
  double normal() {
    const double r = std::sqrt(-2.0 * std::log(1.0 - uniform()));
    return r * std::cos(2.0 * std::numbers::pi * uniform());
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t mix(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t state_[4];
};

}  // namespace genetic
