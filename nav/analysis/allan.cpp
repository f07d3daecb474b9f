// Allan deviation and Haar wavelet variance via cumulative sums (algorithms.md 9.1, 9.2).
#include "nav/analysis/allan.hpp"

#include "nav/analysis/wavelet.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace footnav::analysis {
namespace {

/// S_0 = 0, S_k = sum_{i<=k} (y_i - mean), k = 1..N. Removing the mean does not change
/// any second difference but keeps the sums small, so the differences stay accurate
/// (an accelerometer's z axis would otherwise sum g over an hour).
std::vector<double> centredCumsum(std::span<const double> y) {
  long double mean = 0.0L;
  for (double v : y) mean += v;
  mean /= static_cast<long double>(y.size());
  std::vector<double> s(y.size() + 1);
  long double acc = 0.0L;
  s[0] = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    acc += static_cast<long double>(y[i]) - mean;
    s[i + 1] = static_cast<double>(acc);
  }
  return s;
}

/// sum_k (S_{k+2m} - 2 S_{k+m} + S_k)^2 over k = 0 .. N - 2m.
double sumSquaredSecondDifferences(const std::vector<double>& s, std::size_t m) {
  const std::size_t count = s.size() - 2 * m;
  double sum = 0.0;
  const double* p = s.data();
  for (std::size_t k = 0; k < count; ++k) {
    const double d = p[k + 2 * m] - 2.0 * p[k + m] + p[k];
    sum += d * d;
  }
  return sum;
}

void checkTau0(double tau0) {
  if (!(tau0 > 0.0) || !std::isfinite(tau0)) {
    throw std::invalid_argument("Allan deviation: sample interval must be positive, got " +
                                std::to_string(tau0));
  }
}

}  // namespace

std::vector<std::size_t> logSpacedClusterSizes(std::size_t n, int perDecade,
                                               double minClustersPerM) {
  std::vector<std::size_t> ms;
  if (n < 3 || perDecade < 1) return ms;
  const std::size_t largestM = (n - 1) / 2;  // whole clusters: floor((n - 1) / 2)
  const double limit = std::min(static_cast<double>(n) / std::max(minClustersPerM, 2.0),
                                static_cast<double>(largestM));
  for (int k = 0;; ++k) {
    const double m = std::round(std::pow(10.0, static_cast<double>(k) / perDecade));
    if (m > limit) break;
    const auto um = static_cast<std::size_t>(m);
    if (ms.empty() || ms.back() != um) ms.push_back(um);
  }
  return ms;
}

AllanCurve overlappingAllan(std::span<const double> y, double tau0,
                            std::span<const std::size_t> clusterSizes) {
  checkTau0(tau0);
  const std::size_t n = y.size();
  for (std::size_t m : clusterSizes) {
    if (m == 0) throw std::invalid_argument("Allan deviation: cluster size 0");
    if (n < 2 * m + 1) {
      throw InsufficientSamplesError("Allan deviation at cluster size m=" + std::to_string(m) +
                                         " (tau=" + std::to_string(static_cast<double>(m) * tau0) +
                                         " s) needs at least " + std::to_string(2 * m + 1) +
                                         " samples, got " + std::to_string(n),
                                     2 * m + 1, n);
    }
  }
  AllanCurve curve;
  curve.tau0 = tau0;
  curve.samples = n;
  if (clusterSizes.empty()) return curve;
  const std::vector<double> s = centredCumsum(y);
  for (std::size_t m : clusterSizes) {
    AllanPoint p;
    p.m = m;
    p.tau = static_cast<double>(m) * tau0;
    p.terms = n + 1 - 2 * m;
    // sigma^2 = sum (theta_{k+2m} - 2 theta_{k+m} + theta_k)^2 / (2 tau^2 (N + 1 - 2m)),
    // theta = tau0 S, tau = m tau0: the tau0 cancels.
    const double md = static_cast<double>(m);
    const double avar =
        sumSquaredSecondDifferences(s, m) / (2.0 * md * md * static_cast<double>(p.terms));
    p.adev = std::sqrt(avar);
    p.relError = 1.0 / std::sqrt(2.0 * (static_cast<double>(n) / md - 1.0));
    p.lo = p.adev * std::max(0.0, 1.0 - p.relError);
    p.hi = p.adev * (1.0 + p.relError);
    curve.points.push_back(p);
  }
  return curve;
}

AllanCurve overlappingAllan(std::span<const double> y, double tau0, int perDecade) {
  const auto ms = logSpacedClusterSizes(y.size(), perDecade);
  if (ms.empty()) {
    throw InsufficientSamplesError(
        "Allan deviation needs at least 3 samples, got " + std::to_string(y.size()), 3, y.size());
  }
  return overlappingAllan(y, tau0, ms);
}

std::vector<WaveletVariancePoint> haarWaveletVariance(std::span<const double> y, double tau0,
                                                      int maxLevel) {
  checkTau0(tau0);
  const std::size_t n = y.size();
  int top = 0;
  while ((std::size_t{1} << (top + 1)) <= n) ++top;  // M_j = N - 2^j + 1 >= 1
  if (maxLevel >= 1) {
    if (maxLevel > top) {
      const std::size_t need = std::size_t{1} << maxLevel;
      throw InsufficientSamplesError("Haar wavelet variance at level " + std::to_string(maxLevel) +
                                         " needs at least " + std::to_string(need) +
                                         " samples, got " + std::to_string(n),
                                     need, n);
    }
    top = maxLevel;
  }
  std::vector<WaveletVariancePoint> out;
  if (top < 1) return out;
  const std::vector<double> s = centredCumsum(y);
  for (int j = 1; j <= top; ++j) {
    const std::size_t tj = std::size_t{1} << (j - 1);  // scale tau_j, samples
    const std::size_t Lj = 2 * tj;                     // filter length L_j = 2^j
    // W_{j,t} = (1/(2 tau_j)) (sum_{l<tau_j} y_{t-l} - sum_{tau_j<=l<2tau_j} y_{t-l})
    //         = (S_{t+1} - 2 S_{t+1-tau_j} + S_{t+1-2tau_j}) / (2 tau_j), t = L_j-1..N-1.
    double sum = 0.0;
    for (std::size_t t = Lj - 1; t < n; ++t) {
      const double w =
          (s[t + 1] - 2.0 * s[t + 1 - tj] + s[t + 1 - Lj]) / (2.0 * static_cast<double>(tj));
      sum += w * w;
    }
    WaveletVariancePoint p;
    p.level = j;
    p.tau = static_cast<double>(tj) * tau0;
    p.terms = n - Lj + 1;
    p.variance = sum / static_cast<double>(p.terms);
    out.push_back(p);
  }
  return out;
}

double paperWaveletVariance(std::span<const double> y, std::size_t m) {
  if (m == 0) throw std::invalid_argument("wavelet variance: scale 0");
  const std::size_t n = y.size();
  if (n < 2 * m) {
    throw InsufficientSamplesError("wavelet variance (eq. 1) at tau=" + std::to_string(m) +
                                       " samples needs at least " + std::to_string(2 * m) +
                                       " samples, got " + std::to_string(n),
                                   2 * m, n);
  }
  const std::size_t blocks = n / (2 * m);
  const double norm = 1.0 / std::sqrt(2.0 * static_cast<double>(m));
  double meansq = 0.0;
  for (std::size_t b = 0; b < blocks; ++b) {
    // Haar psi: +1 on the first half of the block, -1 on the second (eq. 1).
    const auto first = y.begin() + static_cast<std::ptrdiff_t>(2 * m * b);
    const auto mid = first + static_cast<std::ptrdiff_t>(m);
    const double c = norm * (std::accumulate(first, mid, 0.0) -
                             std::accumulate(mid, mid + static_cast<std::ptrdiff_t>(m), 0.0));
    meansq += c * c;
  }
  meansq /= static_cast<double>(blocks);
  return meansq / static_cast<double>(m);
}

}  // namespace footnav::analysis
