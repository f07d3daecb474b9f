// Gaps in the data are never integrated (PipelineConfig::gapSeconds), and the
// adaptive stance detector with its watchdog finds stances that the fixed
// thresholds miss (DetectorConfig::adaptive, watchdog).
#include "nav/attitude/rotation.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/pipeline.hpp"
#include "nav/sim/simulator.hpp"
#include "nav/zupt/detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace footnav {
namespace {

struct Result {
  std::vector<NavEpoch> epochs;
  RunCounters counters;
};

Result run(const std::vector<ImuSample>& samples, const PipelineConfig& cfg, double rate,
           const StartPose& start = {}) {
  Result r;
  Pipeline p(cfg, start, rate);
  p.push(std::span<const ImuSample>(samples), r.epochs);
  p.finish(r.epochs);
  r.counters = p.counters();
  return r;
}

sim::SimResult squareWalk(bool mag) {
  sim::SimConfig c;
  c.route = "square";
  c.seed = 4;
  c.magnetometer = mag;
  return sim::simulate(c);
}

/// Removes `seconds` of samples starting at `fraction` of the walk.
std::vector<ImuSample> withGap(const std::vector<ImuSample>& s, double fraction, double seconds,
                               double rate) {
  const auto i0 = static_cast<std::size_t>(fraction * static_cast<double>(s.size()));
  const auto n = static_cast<std::size_t>(seconds * rate);
  std::vector<ImuSample> out(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(i0));
  out.insert(out.end(), s.begin() + static_cast<std::ptrdiff_t>(i0 + n), s.end());
  return out;
}

double rmse(const std::vector<NavEpoch>& e, std::size_t est, const std::vector<TruthPoint>& truth) {
  std::vector<eval::TrackPoint> t;
  for (const NavEpoch& x : e) t.push_back({x.t, x.est[est].p});
  return eval::errorsAgainstTruth(t, truth).rmse2d;
}

TEST(Gaps, NeverIntegratedAndCounted) {
  const sim::SimResult w = squareWalk(true);
  const auto gapped = withGap(w.log.samples, 0.35, 1.5, w.log.rateHz);
  StartPose start;
  start.position = w.truth.front().p;
  const Result r = run(gapped, PipelineConfig{}, w.log.rateHz, start);
  EXPECT_EQ(r.counters.gaps, 1u);
  EXPECT_NEAR(r.counters.longestGapSeconds, 1.5, 0.02);
  EXPECT_GE(r.counters.heldSeconds, r.counters.gapSeconds);
  // Held epochs (after the gap, before the next stance) do not move.
  for (std::size_t i = 1; i < r.epochs.size(); ++i) {
    if (!r.epochs[i].gap) continue;
    if (r.epochs[i - 1].gap) {
      for (std::size_t k = 0; k < kEstimatorCount; ++k)
        EXPECT_EQ(r.epochs[i].est[k].p, r.epochs[i - 1].est[k].p);
    }
  }
  // Every estimator stays on the walk (integrated blindly, the 1.5 s made metres).
  for (std::size_t k = 0; k < kEstimatorCount; ++k) EXPECT_LT(rmse(r.epochs, k, w.truth), 0.5);
  PipelineConfig blind;
  blind.gapSeconds = 100.0;  // the old behaviour: integrated as one clamped step
  const Result b = run(gapped, blind, w.log.rateHz, start);
  EXPECT_GT(rmse(b.epochs, 2, w.truth), rmse(r.epochs, 2, w.truth));
}

TEST(Gaps, AClockJumpWithNoSampleLostIsNotAGap) {
  // t jumps 1.5 s forward while the sequence counter runs on: the samples are
  // contiguous, only the clock jumped. The reader reads it as one period
  // (io::foldClockJumps), so the navigation sees no gap.
  const sim::SimResult w = squareWalk(true);
  ASSERT_TRUE(w.log.samples.front().hasSeq);
  io::WalkLog jumped = w.log;
  const std::size_t n = jumped.samples.size();
  for (std::size_t i = n * 35 / 100; i < n; ++i) jumped.samples[i].t += 1.5;
  io::WalkLog folded = jumped;
  io::foldClockJumps(folded);
  EXPECT_EQ(folded.stats.clockJumps, 1u);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(folded.samples[i].t, w.log.samples[i].t, 1e-9);
  StartPose start;
  start.position = w.truth.front().p;
  const Result r = run(folded.samples, PipelineConfig{}, w.log.rateHz, start);
  EXPECT_EQ(r.counters.gaps, 0u);
  // Without a sequence counter nothing tells the jump from lost data: a gap.
  for (ImuSample& s : jumped.samples) s.hasSeq = false;
  io::WalkLog noSeq = jumped;
  io::foldClockJumps(noSeq);
  EXPECT_EQ(noSeq.stats.clockJumps, 0u);
  EXPECT_EQ(run(noSeq.samples, PipelineConfig{}, w.log.rateHz, start).counters.gaps, 1u);
}

TEST(Gaps, AMagnetometerGivesTheFiltersTheTurnAGapHid) {
  // Cut 2 s where the walker turns 90 deg (a corner of the square): the KF and
  // OEKF resume with the magnetometer's heading, not the pre-gap one.
  const sim::SimResult w = squareWalk(true);
  const double rate = w.log.rateHz;
  const auto yawAt = [&](double t) {
    const auto it = std::lower_bound(w.truth.begin(), w.truth.end(), t,
                                     [](const TruthPoint& p, double x) { return p.t < x; });
    return (it == w.truth.end() ? w.truth.back() : *it).yawDeg;
  };
  const auto wrap = [](double d) { return std::remainder(d, 360.0); };
  double t0 = -1.0;
  for (double t = 5.0; t + 2.0 < w.truth.back().t - 5.0; t += 0.05) {
    if (std::abs(wrap(yawAt(t + 2.0) - yawAt(t))) > 80.0) {
      t0 = t;
      break;
    }
  }
  ASSERT_GT(t0, 0.0);
  const auto i0 = static_cast<std::size_t>(t0 * rate);
  std::vector<ImuSample> gapped(w.log.samples.begin(), w.log.samples.begin() + i0);
  gapped.insert(gapped.end(), w.log.samples.begin() + i0 + static_cast<std::size_t>(2.0 * rate),
                w.log.samples.end());
  StartPose start;
  start.position = w.truth.front().p;
  const Result r = run(gapped, PipelineConfig{}, rate, start);
  ASSERT_EQ(r.counters.gaps, 1u);
  // The first epoch after the resume: heading within 10 deg of the truth's.
  for (std::size_t i = 1; i < r.epochs.size(); ++i) {
    if (r.epochs[i - 1].gap && !r.epochs[i].gap) {
      for (std::size_t k = 1; k < kEstimatorCount; ++k) {
        const double yaw = yawOf(r.epochs[i].est[k].q) * kRadToDeg;
        EXPECT_LT(std::abs(wrap(yaw - yawAt(r.epochs[i].t))), 10.0) << "estimator " << k;
      }
      break;
    }
  }
}

TEST(Gaps, CleanWalkUnchanged) {
  const sim::SimResult w = squareWalk(true);
  const Result r = run(w.log.samples, PipelineConfig{}, w.log.rateHz);
  EXPECT_EQ(r.counters.gaps, 0u);
  for (const NavEpoch& e : r.epochs) EXPECT_FALSE(e.gap);
}

TEST(Stance, AdaptiveThresholdFindsStancesTheFixedOneMisses) {
  const sim::SimResult w = squareWalk(false);
  // Thresholds below the sensor noise of this walk: the fixed detector
  // finds almost nothing after the still start.
  PipelineConfig strict;
  strict.detector.gyroMax = 0.001;
  strict.detector.accVarMax = 1e-6;
  strict.detector.adaptMax = 1000.0;
  strict.detector.watchdogMax = 2000.0;
  PipelineConfig fixed = strict;
  fixed.detector.adaptive = false;
  fixed.detector.watchdog = false;
  const auto stanceStarts = [](const Result& r) {
    std::size_t n = 0;
    bool prev = false;
    for (const NavEpoch& e : r.epochs) {
      if (e.detector.stance && !prev) ++n;
      prev = e.detector.stance;
    }
    return n;
  };
  StartPose start;
  start.position = w.truth.front().p;
  start.headingDeg = w.truth.front().yawDeg;
  const Result a = run(w.log.samples, strict, w.log.rateHz, start);
  const Result f = run(w.log.samples, fixed, w.log.rateHz, start);
  const std::size_t truthStances = w.stanceIntervals.size();
  EXPECT_LT(stanceStarts(f), truthStances / 2);
  EXPECT_GE(stanceStarts(a), truthStances * 8 / 10);
  EXPECT_LT(a.counters.longestNoStanceSeconds, 3.0);
  EXPECT_LT(rmse(a.epochs, 2, w.truth), rmse(f.epochs, 2, w.truth));
  // The threshold in use is reported with every sample.
  const float maxTau =
      std::max_element(a.epochs.begin(), a.epochs.end(), [](const NavEpoch& x, const NavEpoch& y) {
        return x.detector.threshold < y.detector.threshold;
      })->detector.threshold;
  EXPECT_GT(maxTau, 1.5f);
}

TEST(Stance, DefaultsLeaveOrdinaryWalkingAlone) {
  // The simulated walk meets the fixed thresholds in every stride: tau stays
  // at 1 through the walking, and the watchdog never acts.
  const sim::SimResult w = squareWalk(true);
  const Result r = run(w.log.samples, PipelineConfig{}, w.log.rateHz);
  EXPECT_EQ(r.counters.watchdogActions, 0u);
  std::size_t raised = 0;
  for (const NavEpoch& e : r.epochs) raised += e.detector.threshold > 1.0f ? 1 : 0;
  EXPECT_LT(static_cast<double>(raised), 0.05 * static_cast<double>(r.epochs.size()));
}

TEST(Stance, WatchdogActsWhenTheFootWalksWithoutStance) {
  const sim::SimResult w = squareWalk(false);
  PipelineConfig cfg;
  cfg.detector.adaptive = false;  // the watchdog alone
  cfg.detector.gyroMax = 0.001;
  cfg.detector.accVarMax = 1e-6;
  cfg.detector.watchdogMax = 2000.0;
  const Result r = run(w.log.samples, cfg, w.log.rateHz);
  EXPECT_GT(r.counters.watchdogActions, 0u);
  bool flagged = false;
  for (const NavEpoch& e : r.epochs) flagged = flagged || e.detector.watchdog;
  EXPECT_TRUE(flagged);
}

TEST(Stance, ShortStancesOfARunAreFound) {
  // The middle third of the walk runs: the foot is flat for ~70 ms, less
  // than the 0.15 s variance window, so the full windows find no stance
  // there. After the watchdog has acted twice the short windows do.
  sim::SimConfig c;
  c.route = "corridor";
  c.seed = 7;
  c.rateHz = 200.0;
  c.gait = sim::GaitConfig::preset("run");
  const sim::SimResult w = sim::simulate(c);
  StartPose start;
  start.position = w.truth.front().p;
  PipelineConfig off;
  off.detector.watchdogShortStance = 0.0;
  const Result r0 = run(w.log.samples, off, w.log.rateHz, start);
  const Result r = run(w.log.samples, PipelineConfig{}, w.log.rateHz, start);
  EXPECT_GT(r0.counters.longestNoStanceSeconds, 5.0);
  EXPECT_LT(r.counters.longestNoStanceSeconds, 0.5 * r0.counters.longestNoStanceSeconds);
  EXPECT_LT(rmse(r.epochs, 1, w.truth), 0.7 * rmse(r0.epochs, 1, w.truth));
  // Ordinary walking never enters the mode: the square walk is unchanged.
  const sim::SimResult sq = squareWalk(true);
  const Result a = run(sq.log.samples, off, sq.log.rateHz);
  const Result b = run(sq.log.samples, PipelineConfig{}, sq.log.rateHz);
  ASSERT_EQ(a.epochs.size(), b.epochs.size());
  for (std::size_t i = 0; i < a.epochs.size(); ++i) {
    ASSERT_EQ(a.epochs[i].detector.stance, b.epochs[i].detector.stance) << i;
  }
}

}  // namespace
}  // namespace footnav
