// Overlapping Allan deviation (IEEE Std 952 Annex C; algorithms.md 9.1) and the Haar
// wavelet variance of the seed paper's eq. 1 (algorithms.md 9.2).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace footnav::analysis {

/// One point of an Allan deviation curve.
struct AllanPoint {
  std::size_t m = 0;      ///< cluster size, samples
  double tau = 0.0;       ///< s, m * tau0
  double adev = 0.0;      ///< Allan deviation, unit of y
  double relError = 0.0;  ///< relative uncertainty of adev, 1 / sqrt(2 (N/m - 1))
  double lo = 0.0;        ///< adev * (1 - relError), clamped at 0
  double hi = 0.0;        ///< adev * (1 + relError)
  std::size_t terms = 0;  ///< number of overlapping second differences, N + 1 - 2m
};

struct AllanCurve {
  double tau0 = 0.0;        ///< s, sample interval
  std::size_t samples = 0;  ///< N
  std::vector<AllanPoint> points;
};

/// Cluster sizes m = round(10^(k / perDecade)), k = 0, 1, ..., without repeats, up to
/// m <= n / minClustersPerM (default 5: relative uncertainty <= 35 %) and m <= (n-1)/2.
[[nodiscard]] std::vector<std::size_t> logSpacedClusterSizes(std::size_t n, int perDecade = 10,
                                                             double minClustersPerM = 5.0);

/// Overlapping Allan deviation of rate samples y at interval tau0 (algorithms.md 9.1),
/// at the given cluster sizes. The integrated signal is theta_0 = 0,
/// theta_k = tau0 sum_{i<=k} y_i (k = 1..N), so there are N + 1 - 2m terms; O(N) per m.
/// Throws InsufficientSamplesError when a cluster size needs more than N samples
/// (m >= 1 and N >= 2m + 1), std::invalid_argument for m = 0 or tau0 <= 0.
[[nodiscard]] AllanCurve overlappingAllan(std::span<const double> y, double tau0,
                                          std::span<const std::size_t> clusterSizes);
/// Same at logSpacedClusterSizes(N, perDecade).
[[nodiscard]] AllanCurve overlappingAllan(std::span<const double> y, double tau0,
                                          int perDecade = 10);

struct WaveletVariancePoint {
  int level = 0;          ///< j; scale tau_j = 2^(j-1) samples
  double tau = 0.0;       ///< s, 2^(j-1) * tau0
  double variance = 0.0;  ///< unbiased Haar MODWT wavelet variance nu^2(tau_j)
  std::size_t terms = 0;  ///< M_j = N - 2^j + 1
};

/// Haar MODWT wavelet variance at levels 1..maxLevel (algorithms.md 9.2):
/// W_{j,t} = (ybar_t(tau_j) - ybar_{t-tau_j}(tau_j)) / 2, nu^2 = mean of W^2 over
/// t = L_j - 1 .. N - 1. Twice it equals the overlapping Allan variance at m = tau_j.
/// maxLevel < 1: every level with M_j >= 1. Throws InsufficientSamplesError when
/// maxLevel needs more samples (N >= 2^maxLevel).
[[nodiscard]] std::vector<WaveletVariancePoint> haarWaveletVariance(std::span<const double> y,
                                                                    double tau0, int maxLevel = 0);

/// The seed paper's eq. 1 as read in algorithms.md 9.2 [I-11]: the mean square of the
/// Haar coefficients at non-overlapping offsets 0, 2m, 4m, ..., divided by m; equal to
/// the non-overlapping Allan variance at cluster size m. Needs N >= 2m.
[[nodiscard]] double paperWaveletVariance(std::span<const double> y, std::size_t m);

}  // namespace footnav::analysis
