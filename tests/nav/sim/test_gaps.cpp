// The fault classes of issue 12 item 5: data gaps (missing rows, NaN rows,
// clock jumps) with the truth kept, multi-sample spikes anywhere, slow slips
// of a given distance, saturation below the sensor's range.
#include "nav/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace footnav::sim {
namespace {

SimConfig idealWith(const std::string& faults, double rate = 100.0) {
  SimConfig c;
  c.route = "square";
  c.noise = NoiseModel::ideal();
  c.rateHz = rate;
  c.faults = FaultConfig::parse(faults);
  return c;
}

TEST(SimGaps, NewKeysParseAndRoundTrip) {
  const FaultConfig f = FaultConfig::parse(
      "spikes=4,spike_len=3,spike_any=1,spike_acc_min=5,spike_gyr_min=1,slips=2,slip_m=0.06,"
      "clip_g=6,clip_dps=500,gaps=2,gap_s=2.5,gap_min_s=1.5,gap_kind=mixed");
  EXPECT_EQ(f.spikeSamples, 3);
  EXPECT_TRUE(f.spikeAnywhere);
  EXPECT_DOUBLE_EQ(f.spikeAccMin, 5.0);
  EXPECT_DOUBLE_EQ(f.slipDistance, 0.06);
  EXPECT_DOUBLE_EQ(f.clipGyrDps, 500.0);
  EXPECT_EQ(f.gaps, 2);
  EXPECT_EQ(f.gapKind, FaultConfig::GapKind::Mixed);
  EXPECT_TRUE(FaultConfig::parse(f.toString()) == f);
  EXPECT_TRUE(FaultConfig::parse("clip_g=8").any());
  EXPECT_THROW((void)FaultConfig::parse("gap_kind=soon"), std::invalid_argument);
  EXPECT_THROW((void)FaultConfig::parse("spike_len=0"), std::invalid_argument);
  EXPECT_THROW((void)FaultConfig::parse("spike_any=2"), std::invalid_argument);
  // gap lengths must be ordered
  SimConfig bad = idealWith("gaps=1,gap_s=1,gap_min_s=2");
  EXPECT_THROW((void)simulate(bad), std::invalid_argument);
}

TEST(SimGaps, DropGapRemovesRowsAndKeepsTheTruth) {
  const SimResult r = simulate(idealWith("gaps=2,gap_s=3,gap_min_s=1,gap_kind=drop"));
  ASSERT_EQ(r.faults.gaps.size(), 2u);
  std::size_t missing = 0;
  for (const FaultRecord::Gap& g : r.faults.gaps) {
    EXPECT_EQ(g.kind, FaultConfig::GapKind::Drop);
    EXPECT_GE(g.seconds, 1.0);
    EXPECT_LE(g.seconds, 3.0);
    EXPECT_NEAR(static_cast<double>(g.samples), g.seconds * 100.0, 1.0);
    missing += g.samples;
  }
  EXPECT_EQ(r.truth.size(), r.log.samples.size() + missing);
  // The log's t and seq jump over each gap; the truth runs through it.
  double biggestStep = 0.0;
  for (std::size_t k = 1; k < r.log.samples.size(); ++k) {
    biggestStep = std::max(biggestStep, r.log.samples[k].t - r.log.samples[k - 1].t);
  }
  EXPECT_GE(biggestStep, 1.0);
  for (std::size_t k = 1; k < r.truth.size(); ++k) {
    EXPECT_NEAR(r.truth[k].t - r.truth[k - 1].t, 0.01, 1e-9);
  }
}

TEST(SimGaps, NanGapKeepsRowsWithNaNValues) {
  const SimResult r = simulate(idealWith("gaps=1,gap_kind=nan"));
  ASSERT_EQ(r.faults.gaps.size(), 1u);
  std::size_t nan = 0;
  for (const ImuSample& s : r.log.samples) nan += s.acc.allFinite() ? 0 : 1;
  EXPECT_EQ(nan, r.faults.gaps[0].samples);
  EXPECT_EQ(r.truth.size(), r.log.samples.size());
}

TEST(SimGaps, JumpShiftsTheClockOfLogAndTruthAlike) {
  const SimResult r = simulate(idealWith("gaps=1,gap_kind=jump,gap_s=2,gap_min_s=2"));
  ASSERT_EQ(r.faults.gaps.size(), 1u);
  const SimResult clean = simulate(idealWith(""));
  ASSERT_EQ(r.log.samples.size(), clean.log.samples.size());  // no row missing
  const std::size_t k = r.faults.gaps[0].firstSeq;
  EXPECT_NEAR(r.log.samples[k].t - r.log.samples[k - 1].t, 2.01, 1e-9);
  EXPECT_NEAR(r.truth[k].t, r.log.samples[k].t, 1e-12);
  EXPECT_EQ(r.log.samples[k].acc, clean.log.samples[k].acc);  // same motion, later clock
}

TEST(SimGaps, MultiSampleSpikesReachTheSwing) {
  const SimResult r = simulate(
      idealWith("spikes=40,spike_len=3,spike_any=1,spike_acc_min=5,spike_acc=30,spike_gyr_min=1,"
                "spike_gyr=5"));
  const SimResult clean = simulate(idealWith(""));
  ASSERT_EQ(r.log.samples.size(), clean.log.samples.size());
  int inSwing = 0;
  int runs = 0;
  int longest = 0;
  int run = 0;
  for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
    const double da = (r.log.samples[k].acc - clean.log.samples[k].acc).norm();
    if (da > 1e-9) {
      EXPECT_GE(da, 5.0 - 1e-9);
      EXPECT_LE(da, 30.0 + 1e-9);
      ++run;
      const double t = r.log.samples[k].t;
      bool stance = false;
      for (const auto& [t0, t1] : r.contactIntervals) stance = stance || (t >= t0 && t <= t1);
      inSwing += stance ? 0 : 1;
    } else if (run > 0) {
      ++runs;
      longest = std::max(longest, run);
      run = 0;
    }
  }
  EXPECT_GT(inSwing, 5);
  EXPECT_GE(longest, 2);
  EXPECT_LE(longest, 6);  // two spikes may touch
  EXPECT_GT(runs, 30);
}

TEST(SimGaps, SlipDistanceIsHonoured) {
  const SimResult r = simulate(idealWith("slips=6,slip_m=0.06"));
  ASSERT_EQ(r.faults.slips.size(), 6u);
  for (const FaultRecord::Slip& s : r.faults.slips) {
    EXPECT_GE(s.displacement.norm(), 0.02 - 1e-12);
    EXPECT_LE(s.displacement.norm(), 0.06 + 1e-12);
  }
}

TEST(SimGaps, ClipSaturatesBelowTheRange) {
  SimConfig c = idealWith("clip_g=2,clip_dps=200");
  c.gait = GaitConfig::preset("fast");
  const SimResult r = simulate(c);
  double acc = 0.0;
  double gyr = 0.0;
  for (const ImuSample& s : r.log.samples) {
    acc = std::max(acc, s.acc.cwiseAbs().maxCoeff());
    gyr = std::max(gyr, s.gyr.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(acc, 2.0 * kStandardGravity, 1e-9);
  EXPECT_NEAR(gyr, 200.0 * kDegToRad, 1e-9);
}

}  // namespace
}  // namespace footnav::sim
