// SampleClock: the sensor's regular clock behind jittered time stamps.
#include "nav/ins/sample_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace footnav {
namespace {

struct Walk {
  std::vector<double> stamps;  // what the log says
  std::vector<double> truth;   // when the samples were taken
};

// Samples every `period` s with `lost` of them missing, stamped with
// uniform jitter of +-`jitter` periods.
Walk jittered(double period, int n, double jitter, const std::vector<int>& lost, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  Walk w;
  for (int i = 0; i < n; ++i) {
    bool gone = false;
    for (int l : lost) gone = gone || l == i;
    if (gone) continue;
    const double t = i * period;
    w.truth.push_back(t);
    w.stamps.push_back(t + u(rng) * period);
  }
  return w;
}

// Largest error of the clock's steps against the true steps, in periods.
double worstStepError(const Walk& w, double period) {
  SampleClock clock(period);
  clock.restart(w.stamps[0]);
  double worst = 0.0;
  for (std::size_t i = 1; i < w.stamps.size(); ++i) {
    const double dt = clock.step(w.stamps[i]);
    worst = std::max(worst, std::abs(dt - (w.truth[i] - w.truth[i - 1])) / period);
  }
  return worst;
}

TEST(SampleClock, RegularStampsPassThrough) {
  SampleClock clock(0.01);
  clock.restart(0.0);
  for (int i = 1; i <= 1000; ++i) EXPECT_NEAR(clock.step(i * 0.01), 0.01, 1e-12);
}

TEST(SampleClock, JitterIsLeftOut) {
  // +-0.3 periods of jitter: the stamps' own steps are off by up to 0.6
  // periods; the clock's by a few hundredths once its phase has settled.
  const double period = 1.0 / 60.0;
  const Walk w = jittered(period, 6000, 0.3, {}, 1);
  SampleClock clock(period);
  clock.restart(w.stamps[0]);
  double worstAfter = 0.0;
  double worstRaw = 0.0;
  for (std::size_t i = 1; i < w.stamps.size(); ++i) {
    const double dt = clock.step(w.stamps[i]);
    const double truth = w.truth[i] - w.truth[i - 1];
    if (i > 200) worstAfter = std::max(worstAfter, std::abs(dt - truth) / period);
    worstRaw = std::max(worstRaw, std::abs(w.stamps[i] - w.stamps[i - 1] - truth) / period);
  }
  EXPECT_GT(worstRaw, 0.5);
  EXPECT_LT(worstAfter, 0.1);
}

TEST(SampleClock, LostSamplesKeepTheirTime) {
  const double period = 0.0025;
  const Walk w = jittered(period, 40000, 0.2, {500, 501, 9000, 20000, 20001, 20002}, 2);
  EXPECT_LT(worstStepError(w, period), 0.35);
  // The clock's time never drifts from the samples' own.
  SampleClock clock(period);
  clock.restart(w.stamps[0]);
  double c = w.truth[0];
  for (std::size_t i = 1; i < w.stamps.size(); ++i) c += clock.step(w.stamps[i]);
  EXPECT_NEAR(c, w.truth.back(), 0.2 * period);
}

TEST(SampleClock, NonIncreasingStampsGiveZero) {
  SampleClock clock(0.01);
  clock.restart(1.0);
  EXPECT_DOUBLE_EQ(clock.step(1.0), 0.0);
  EXPECT_DOUBLE_EQ(clock.step(0.5), 0.0);
  EXPECT_NEAR(clock.step(1.01), 0.01, 1e-12);
}

TEST(SampleClock, AWrongNominalRateIsNotImposed) {
  // The module runs at 200 Hz but the rate was guessed as 100 Hz: after the
  // mean of the stamps' steps has shown it, the stamps' own steps are used.
  SampleClock clock(0.01);
  clock.restart(0.0);
  double last = 0.0;
  for (int i = 1; i <= 2000; ++i) last = clock.step(i * 0.005);
  EXPECT_NEAR(last, 0.005, 1e-12);
}

}  // namespace
}  // namespace footnav
