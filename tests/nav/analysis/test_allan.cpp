// Allan deviation against the reference vector, the Haar wavelet variance relation
// (algorithms.md 9.2) and brute-force definitions.
#include "nav/analysis/allan.hpp"
#include "nav/analysis/wavelet.hpp"
#include "synthetic_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fa = footnav::analysis;

namespace {

const std::string kDir = std::string(FOOTNAV_TEST_DATA) + "/refvectors/wavelet/";

std::vector<double> readAdevInput() {
  std::ifstream in(kDir + "adev_input.csv");
  EXPECT_TRUE(in.good());
  std::vector<double> y;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "y") continue;
    y.push_back(std::stod(line));
  }
  return y;
}

TEST(Allan, MatchesReferenceVector) {
  const auto y = readAdevInput();
  ASSERT_EQ(y.size(), 200000u);
  std::ifstream in(kDir + "adev_expected.csv");
  std::string line;
  std::getline(in, line);  // tau_s,adev
  std::vector<std::size_t> ms;
  std::vector<double> want;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string a, b;
    std::getline(ss, a, ',');
    std::getline(ss, b, ',');
    ms.push_back(static_cast<std::size_t>(std::llround(std::stod(a) * 100.0)));
    want.push_back(std::stod(b));
  }
  ASSERT_EQ(ms.size(), 43u);
  const auto curve = fa::overlappingAllan(y, 0.01, ms);
  ASSERT_EQ(curve.points.size(), ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) {
    EXPECT_NEAR(curve.points[i].adev / want[i], 1.0, 1e-9) << "m=" << ms[i];
    EXPECT_DOUBLE_EQ(curve.points[i].tau, static_cast<double>(ms[i]) * 0.01);
  }
  // The default grid is the same m = round(10^(k/10)) sequence.
  const auto grid = fa::logSpacedClusterSizes(y.size());
  ASSERT_GE(grid.size(), ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) EXPECT_EQ(grid[i], ms[i]);
  EXPECT_LE(grid.back() * 5, y.size());
}

TEST(Allan, BruteForceDefinitionAndUncertainty) {
  const auto y =
      fa::test::makeNoise({.white = 0.02, .randomWalk = 1e-3, .offset = 9.8}, 2001, 0.01, 3);
  const std::vector<std::size_t> ms = {1, 3, 10, 77, 1000};
  const auto curve = fa::overlappingAllan(y, 0.01, ms);
  for (const auto& p : curve.points) {
    // theta_0 = 0, theta_k = tau0 sum_{i<=k} y_i (no mean removal here).
    std::vector<long double> th(y.size() + 1, 0.0L);
    for (std::size_t k = 0; k < y.size(); ++k) th[k + 1] = th[k] + 0.01L * y[k];
    long double s = 0.0L;
    for (std::size_t k = 0; k + 2 * p.m < th.size(); ++k) {
      const long double d = th[k + 2 * p.m] - 2 * th[k + p.m] + th[k];
      s += d * d;
    }
    const double tau = p.tau;
    const double want = std::sqrt(static_cast<double>(
        s / (2.0L * tau * tau * static_cast<long double>(y.size() + 1 - 2 * p.m))));
    EXPECT_NEAR(p.adev / want, 1.0, 1e-9) << p.m;
    EXPECT_NEAR(p.relError, 1.0 / std::sqrt(2.0 * (2001.0 / p.m - 1.0)), 1e-15);
    EXPECT_LT(p.lo, p.adev);
    EXPECT_GT(p.hi, p.adev);
  }
}

TEST(Allan, TooFewSamplesForAClusterSizeIsAClearError) {
  const std::vector<double> y(100, 1.0);
  const std::vector<std::size_t> ms = {10, 50};
  try {
    (void)fa::overlappingAllan(y, 0.01, ms);
    FAIL() << "no exception";
  } catch (const fa::InsufficientSamplesError& e) {
    EXPECT_EQ(e.needed(), 101u);
    EXPECT_NE(std::string(e.what()).find("needs at least 101 samples"), std::string::npos);
  }
  EXPECT_THROW((void)fa::overlappingAllan(std::vector<double>{1.0, 2.0}, 0.01),
               fa::InsufficientSamplesError);
  const std::vector<std::size_t> zero = {0};
  EXPECT_THROW((void)fa::overlappingAllan(y, 0.01, zero), std::invalid_argument);
  EXPECT_THROW((void)fa::overlappingAllan(y, 0.0, ms), std::invalid_argument);
  EXPECT_THROW((void)fa::haarWaveletVariance(y, 0.01, 7), fa::InsufficientSamplesError);
}

TEST(Allan, HaarWaveletVarianceIsHalfTheAllanVariance) {
  const auto y = fa::test::makeNoise({.white = 0.01, .randomWalk = 2e-4}, 20000, 0.01, 5);
  const auto wv = fa::haarWaveletVariance(y, 0.01, 8);
  ASSERT_EQ(wv.size(), 8u);
  std::vector<std::size_t> ms;
  for (const auto& p : wv) ms.push_back(std::size_t{1} << (p.level - 1));
  const auto curve = fa::overlappingAllan(y, 0.01, ms);
  for (std::size_t i = 0; i < wv.size(); ++i) {
    EXPECT_NEAR(2.0 * wv[i].variance / (curve.points[i].adev * curve.points[i].adev), 1.0, 1e-9);
    EXPECT_EQ(wv[i].terms, y.size() - 2 * ms[i] + 1);
  }
  // Level 3 by the definition of 9.2 (sums of y, no cumulative sums).
  const std::size_t tj = 4;
  double sum = 0.0;
  for (std::size_t t = 2 * tj - 1; t < y.size(); ++t) {
    double a = 0.0, b = 0.0;
    for (std::size_t l = 0; l < tj; ++l) a += y[t - l];
    for (std::size_t l = tj; l < 2 * tj; ++l) b += y[t - l];
    const double w = (a - b) / (2.0 * tj);
    sum += w * w;
  }
  EXPECT_NEAR(wv[2].variance / (sum / static_cast<double>(y.size() - 2 * tj + 1)), 1.0, 1e-9);
}

TEST(Allan, PaperEq1IsTheNonOverlappingAllanVariance) {
  const auto y = fa::test::makeNoise({.white = 0.01}, 10007, 0.01, 9);
  for (std::size_t m : {1u, 4u, 25u, 300u}) {
    const std::size_t blocks = y.size() / (2 * m);
    double s = 0.0;
    for (std::size_t b = 0; b < blocks; ++b) {
      double y1 = 0.0, y2 = 0.0;
      for (std::size_t i = 0; i < m; ++i) {
        y1 += y[2 * m * b + i];
        y2 += y[2 * m * b + m + i];
      }
      const double d = (y1 - y2) / static_cast<double>(m);
      s += 0.5 * d * d;
    }
    EXPECT_NEAR(fa::paperWaveletVariance(y, m) / (s / blocks), 1.0, 1e-9) << m;
  }
  // White noise: sigma^2 = N^2 / tau with tau = m tau0.
  EXPECT_NEAR(fa::paperWaveletVariance(y, 10) / (1e-4 / 0.1), 1.0, 0.2);  // 500 blocks: ~6 % std
  EXPECT_THROW((void)fa::paperWaveletVariance(y, 6000), fa::InsufficientSamplesError);
}

}  // namespace
