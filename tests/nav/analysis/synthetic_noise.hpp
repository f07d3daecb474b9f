// Rate signals of known IEEE 952 noise parameters for the analysis tests (std::mt19937_64).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace footnav::analysis::test {

struct NoiseSpec {
  double white = 0.0;       ///< N, unit*sqrt(s): per-sample std N / sqrt(tau0)
  double flicker = 0.0;     ///< B, unit: Allan floor 0.6643 B
  double randomWalk = 0.0;  ///< K, unit/sqrt(s): b_{k+1} = b_k + K sqrt(tau0) w
  double offset = 0.0;      ///< constant added (e.g. g on an accelerometer's z)
};

/// Flicker (bias instability) as a sum of first-order Gauss-Markov processes with
/// correlation times T_k = 0.1 s * 2^k up to 2e4 s. Each has variance c = B^2 ln(2) / pi,
/// so that the one-sided PSD sum_k 4 c T_k / (1 + (2 pi f T_k)^2) ~ c / (f ln 2) equals
/// IEEE 952's flicker PSD B^2 / (pi f) (two-sided B^2 / (2 pi f)) inside that band.
inline std::vector<double> makeNoise(const NoiseSpec& s, std::size_t n, double tau0,
                                     std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<double> y(n, s.offset);
  const double ws = s.white / std::sqrt(tau0);
  const double rs = s.randomWalk * std::sqrt(tau0);
  std::vector<double> phi, drive, state;
  if (s.flicker > 0.0) {
    const double c = s.flicker * s.flicker * std::log(2.0) / 3.14159265358979323846;
    for (double T = 0.1; T <= 2e4; T *= 2.0) {
      phi.push_back(std::exp(-tau0 / T));
      drive.push_back(std::sqrt(c * (1.0 - phi.back() * phi.back())));
      state.push_back(std::sqrt(c) * g(rng));  // stationary start
    }
  }
  double walk = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double v = ws * g(rng) + walk;
    for (std::size_t k = 0; k < state.size(); ++k) {
      v += state[k];
      state[k] = phi[k] * state[k] + drive[k] * g(rng);
    }
    y[i] += v;
    walk += rs * g(rng);
  }
  return y;
}

}  // namespace footnav::analysis::test
