// Injected faults: the spec parser and what each fault does to the log and the truth.
#include "nav/sim/simulator.hpp"
#include "test_sim_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace footnav::sim {
namespace {

SimConfig idealWith(const std::string& faults, double rate = 100.0) {
  SimConfig c;
  c.noise = NoiseModel::ideal();
  c.rateHz = rate;
  c.faults = FaultConfig::parse(faults);
  return c;
}

std::string parseError(const std::string& spec) {
  try {
    (void)FaultConfig::parse(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

bool inStance(const SimResult& r, double t) {
  for (const auto& [t0, t1] : r.stanceIntervals) {
    if (t >= t0 && t <= t1) return true;
  }
  return false;
}

TEST(SimFaults, ParsesTheCliSpec) {
  const FaultConfig f = FaultConfig::parse("spikes=5,slips=3,lost=10,jitter=200,mag=2");
  EXPECT_EQ(f.spikes, 5);
  EXPECT_EQ(f.slips, 3);
  EXPECT_EQ(f.lostSamples, 10);
  EXPECT_DOUBLE_EQ(f.jitterUs, 200.0);
  EXPECT_EQ(f.magDisturbances, 2);
  EXPECT_TRUE(f.any());
  EXPECT_EQ(f.toString(), "spikes=5,slips=3,lost=10,jitter=200,mag=2");
  EXPECT_TRUE(FaultConfig::parse(f.toString()) == f);
  const FaultConfig g = FaultConfig::parse(" spikes = 2 , spike_acc=12.5,mag_ut=40 ");
  EXPECT_EQ(g.spikes, 2);
  EXPECT_DOUBLE_EQ(g.spikeAcc, 12.5);
  EXPECT_DOUBLE_EQ(g.magDisturbanceUt, 40.0);
  EXPECT_TRUE(FaultConfig::parse(g.toString()) == g);
  EXPECT_FALSE(FaultConfig::parse("").any());
  EXPECT_FALSE(FaultConfig::parse("none").any());
  EXPECT_EQ(FaultConfig{}.toString(), "none");
}

TEST(SimFaults, BadSpecsSayWhatIsWrong) {
  EXPECT_NE(parseError("spikes=5,bogus=1").find("item 2 \"bogus=1\": unknown key \"bogus\""),
            std::string::npos);
  EXPECT_NE(parseError("bogus=1").find("known: spikes, slips, skids, lost, jitter, mag"),
            std::string::npos);
  EXPECT_NE(parseError("spikes").find("expected key=value"), std::string::npos);
  EXPECT_NE(parseError("spikes=-1").find("whole number"), std::string::npos);
  EXPECT_NE(parseError("spikes=2.5").find("whole number"), std::string::npos);
  EXPECT_NE(parseError("lost=x").find("whole number"), std::string::npos);
  EXPECT_NE(parseError("jitter=abc").find("finite number >= 0"), std::string::npos);
  EXPECT_NE(parseError("jitter=-3").find("finite number >= 0"), std::string::npos);
  EXPECT_NE(parseError("jitter=inf").find("finite number"), std::string::npos);
  EXPECT_NE(parseError("mag=1,mag=2").find("given twice"), std::string::npos);
  EXPECT_NE(parseError("spikes=1,").find("empty item"), std::string::npos);
  EXPECT_NE(parseError("slips=3;lost=2").find("fault spec \"slips=3;lost=2\""), std::string::npos);
}

TEST(SimFaults, SpikesHitSingleStanceSamplesOfAccAndGyro) {
  const SimResult clean = simulate(idealWith(""));
  const SimResult r = simulate(idealWith("spikes=5"));
  ASSERT_EQ(r.faults.spikeTimes.size(), 5u);
  ASSERT_EQ(r.log.samples.size(), clean.log.samples.size());
  int hits = 0;
  for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
    const ImuSample& s = r.log.samples[k];
    const ImuSample& c = clean.log.samples[k];
    EXPECT_EQ(r.truth[k].p, clean.truth[k].p);  // truth unaffected
    if (s.acc == c.acc && s.gyr == c.gyr) continue;
    ++hits;
    EXPECT_NEAR((s.acc - c.acc).norm(), 30.0, 1e-9);
    EXPECT_NEAR((s.gyr - c.gyr).norm(), 3.0, 1e-9);
    EXPECT_TRUE(inStance(r, s.t));
    EXPECT_GT(s.t, r.stanceIntervals.front().second);  // not in the alignment period
    EXPECT_LT(s.t, r.stanceIntervals.back().first);
    EXPECT_NE(std::find(r.faults.spikeTimes.begin(), r.faults.spikeTimes.end(), s.t),
              r.faults.spikeTimes.end());
  }
  EXPECT_EQ(hits, 5);
  EXPECT_EQ(metaValue(r.log.meta, "faults"), "spikes=5");
}

TEST(SimFaults, SlipsSlideTheFootSlowlyAndTheImuFeelsIt) {
  const SimResult r = simulate(idealWith("slips=3", 2000.0));
  ASSERT_EQ(r.faults.slips.size(), 3u);
  for (const auto& slip : r.faults.slips) {
    const double d = slip.displacement.norm();
    EXPECT_GT(d, 0.02);
    EXPECT_LT(d, 0.12);
    EXPECT_EQ(slip.displacement.z(), 0.0);
    EXPECT_TRUE(inStance(r, slip.t0) && inStance(r, slip.t1));
    const auto k0 = static_cast<std::size_t>(std::floor(slip.t0 * 2000.0));
    const auto k1 = static_cast<std::size_t>(std::ceil(slip.t1 * 2000.0));
    EXPECT_NEAR((r.states[k1].p - r.states[k0].p - slip.displacement).norm(), 0.0, 1e-12);
    for (std::size_t k = k0; k <= k1; ++k) {
      const TruthState& s = r.states[k];
      EXPECT_LT(s.a.norm(), 0.5);
      EXPECT_EQ(r.log.samples[k].gyr, Vec3::Zero());
      // The multi-condition detector's thresholds (algorithms.md 4.1) still hold.
      EXPECT_NEAR(r.log.samples[k].acc.norm(), kStandardGravity, 0.5);
    }
  }
  // The route still ends on its last waypoint, and the IMU integrates to the truth.
  EXPECT_NEAR((r.truth.back().p - Vec3(0.1, 2.6, 0.0)).norm(), 0.0, 1e-12);
  std::vector<std::size_t> at;
  const auto nav =
      testing::integrateRk4(r.log.samples, {r.states[0].p, r.states[0].v, r.states[0].q}, at);
  double worst = 0.0;
  for (std::size_t i = 0; i < nav.size(); ++i) {
    worst = std::max(worst, (nav[i].p - r.states[at[i]].p).norm());
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(SimFaults, MoreSlipsThanStancesAreClamped) {
  const SimResult r = simulate(idealWith("slips=1000"));
  EXPECT_EQ(r.faults.slips.size(), r.stanceIntervals.size() - 2);
}

TEST(SimFaults, LostSamplesLeaveSeqGaps) {
  const SimResult clean = simulate(idealWith(""));
  const SimResult r = simulate(idealWith("lost=10"));
  EXPECT_EQ(r.faults.lostSamples, 10);
  ASSERT_EQ(r.log.samples.size(), clean.log.samples.size() - 10);
  ASSERT_EQ(r.truth.size(), r.log.samples.size());
  ASSERT_EQ(r.states.size(), r.log.samples.size());
  std::uint64_t missing = 0;
  std::size_t runs = 0;
  for (std::size_t i = 0; i < r.log.samples.size(); ++i) {
    const ImuSample& s = r.log.samples[i];
    EXPECT_TRUE(s.hasSeq);
    EXPECT_EQ(s.t, r.truth[i].t);
    EXPECT_EQ(s.acc, clean.log.samples[s.seq].acc);  // a kept sample is unchanged
    if (i == 0) continue;
    const std::uint64_t gap = s.seq - r.log.samples[i - 1].seq - 1;
    EXPECT_LE(gap, 5u);
    if (gap > 0) ++runs;
    missing += gap;
  }
  EXPECT_EQ(missing, 10u);
  EXPECT_EQ(runs, r.faults.lostRuns.size());
  EXPECT_EQ(r.log.samples.front().seq, 0u);
  EXPECT_EQ(r.log.samples.back().seq, clean.log.samples.size() - 1);
}

TEST(SimFaults, JitterMovesOnlyTheLogTimestamps) {
  const SimResult clean = simulate(idealWith(""));
  const SimResult r = simulate(idealWith("jitter=200"));
  ASSERT_EQ(r.log.samples.size(), clean.log.samples.size());
  std::vector<double> e;
  for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
    EXPECT_EQ(r.truth[k].t, clean.log.samples[k].t);
    EXPECT_EQ(r.log.samples[k].acc, clean.log.samples[k].acc);
    e.push_back(r.log.samples[k].t - r.truth[k].t);
    if (k > 0) {
      EXPECT_GT(r.log.samples[k].t, r.log.samples[k - 1].t);
    }
  }
  double s2 = 0.0;
  for (double x : e) s2 += x * x;
  EXPECT_NEAR(std::sqrt(s2 / static_cast<double>(e.size())) / 200e-6, 1.0, 0.06);
}

TEST(SimFaults, MagDisturbancesAddALocalField) {
  const SimResult clean = simulate(idealWith(""));
  const SimResult r = simulate(idealWith("mag=2"));
  ASSERT_EQ(r.faults.magDisturbances.size(), 2u);
  for (const auto& [t0, t1] : r.faults.magDisturbances) {
    EXPECT_GE(t1 - t0, 2.0 - 1e-9);
    EXPECT_LE(t1 - t0, 5.0 + 1e-9);
    EXPECT_GE(t0, 2.0);
  }
  double peak = 0.0;
  for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
    const double t = r.log.samples[k].t;
    const double d = (r.log.samples[k].mag - clean.log.samples[k].mag).norm();
    bool inside = false;
    for (const auto& [t0, t1] : r.faults.magDisturbances) inside = inside || (t > t0 && t < t1);
    if (!inside) {
      EXPECT_EQ(d, 0.0) << "t=" << t;
    }
    EXPECT_LE(d, 30.0 + 1e-9);
    peak = std::max(peak, d);
    EXPECT_EQ(r.log.samples[k].acc, clean.log.samples[k].acc);
  }
  EXPECT_NEAR(peak, 30.0, 1e-6);
}

}  // namespace
}  // namespace footnav::sim

namespace footnav::sim {
namespace {

std::string logText(const SimResult& r) {
  std::ostringstream os;
  io::writeLog(os, r.log);
  return os.str();
}

TEST(SimFaults, WrittenLogIsByteIdenticalPerSeedAndShowsTheLosses) {
  SimConfig c;
  c.faults = FaultConfig::parse("spikes=5,slips=3,lost=10,jitter=200,mag=2");
  const std::string a = logText(simulate(c));
  EXPECT_EQ(a, logText(simulate(c)));
  c.seed = 9;
  EXPECT_NE(a, logText(simulate(c)));
  EXPECT_EQ(a.rfind("# footnav log v1\n", 0), 0u);
  EXPECT_NE(a.find("# device: model=footnav-sim;fw="), std::string::npos);
  EXPECT_NE(a.find("# faults: spikes=5,slips=3,lost=10,jitter=200,mag=2"), std::string::npos);
  // Read back: the seq column tells the reader about the 10 missing samples.
  const io::WalkLog back = io::parseLog(a, "sim.csv");
  c.seed = 1;
  const SimResult r = simulate(c);
  ASSERT_EQ(back.samples.size(), r.log.samples.size());
  EXPECT_TRUE(back.hasMag);
  EXPECT_EQ(back.rateHz, 100.0);
  for (std::size_t i = 0; i < back.samples.size(); ++i) {
    ASSERT_TRUE(back.samples[i].hasSeq);
    EXPECT_EQ(back.samples[i].seq, r.log.samples[i].seq);
  }
}

}  // namespace
}  // namespace footnav::sim
