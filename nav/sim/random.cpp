#include "nav/sim/random.hpp"

#include <cmath>

namespace footnav::sim {

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Largest multiple of n that fits: values above it would bias the modulo.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t x = m_engine();
  while (x >= limit) x = m_engine();
  return x % n;
}

double Rng::normal() {
  if (m_hasSpare) {
    m_hasSpare = false;
    return m_spare;
  }
  double u = 0.0;
  double v = 0.0;
  double s = 0.0;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  m_spare = v * factor;
  m_hasSpare = true;
  return u * factor;
}

Vec3 Rng::unitVector() {
  // Normalized isotropic gaussian vector; the norm is never 0 in practice,
  // but retry rather than divide by a tiny number.
  for (;;) {
    const Vec3 g(normal(), normal(), normal());
    const double n = g.norm();
    if (n > 1e-6) return g / n;
  }
}

}  // namespace footnav::sim
