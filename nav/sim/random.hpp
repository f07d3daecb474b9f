// Portable random numbers for the simulator. std::mt19937_64 is specified
// bit-exactly by the standard, its distributions are not, so uniform and
// normal variates are made here: 53-bit uniforms and Marsaglia's polar method
// (needs only log and sqrt). Same seed -> same numbers on every platform.
#pragma once

#include "nav/types.hpp"

#include <cstdint>
#include <random>

namespace footnav::sim {

/// SplitMix64 finalizer: spreads a seed and a stream id into an engine seed.
[[nodiscard]] std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream) : m_engine(mixSeed(seed, stream)) {}

  /// Uniform in [0, 1) with 53 random bits.
  [[nodiscard]] double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  [[nodiscard]] double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), unbiased (rejection); n > 0.
  [[nodiscard]] std::uint64_t below(std::uint64_t n);
  /// Standard normal.
  [[nodiscard]] double normal();
  /// Uniformly distributed unit vector.
  [[nodiscard]] Vec3 unitVector();

 private:
  std::mt19937_64 m_engine;
  double m_spare = 0.0;
  bool m_hasSpare = false;
};

}  // namespace footnav::sim
