// The seed paper's Table 4 and headline on its route, simulated with its
// sensor errors: median over 10 seeds.
#include "accuracy_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace footnav {
namespace {
using testing::median;

struct Summary {
  std::array<std::vector<double>, kEstimatorCount> east, north, rmse2d, final;
};

Summary runSeeds(const sim::FaultConfig& faults, int seeds, bool print, double rateHz = 100.0) {
  Summary s;
  for (int seed = 1; seed <= seeds; ++seed) {
    sim::SimConfig cfg;
    cfg.seed = static_cast<std::uint64_t>(seed);
    cfg.rateHz = rateHz;
    cfg.faults = faults;
    const sim::SimResult r = sim::simulate(cfg);
    const auto e = testing::scoreSim(r, PipelineConfig{});
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      s.east[i].push_back(e[i].east.rmse);
      s.north[i].push_back(e[i].north.rmse);
      s.rmse2d[i].push_back(e[i].rmse2d);
      s.final[i].push_back(e[i].final);
    }
    if (print) {
      std::printf(
          "seed %2d  2D RMSE ins %.4f kf %.4f oekf %.4f   final ins %.4f kf %.4f oekf %.4f\n", seed,
          e[0].rmse2d, e[1].rmse2d, e[2].rmse2d, e[0].final, e[1].final, e[2].final);
    }
  }
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    std::printf("%-5s median over %d seeds: E RMSE %.4f  N RMSE %.4f  2D RMSE %.4f  final %.4f m\n",
                estimatorName(static_cast<EstimatorId>(i)), seeds, median(s.east[i]),
                median(s.north[i]), median(s.rmse2d[i]), median(s.final[i]));
  }
  return s;
}

TEST(PaperRoute, OekfMeetsTable4AndTheHeadline) {
  const Summary s = runSeeds(sim::FaultConfig{}, 10, true);
  const std::size_t o = static_cast<std::size_t>(EstimatorId::Oekf);
  EXPECT_LE(median(s.east[o]), 0.0987);   // Table 4, OEKF east RMSE
  EXPECT_LE(median(s.north[o]), 0.0360);  // Table 4, OEKF north RMSE
  EXPECT_LE(median(s.final[o]), 0.243);   // the abstract's 0.243 m
}

TEST(PaperRoute, OekfWithinFivePercentOfKfWithoutOutliers) {
  const Summary s = runSeeds(sim::FaultConfig{}, 10, false);
  const double kf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Kf)]);
  const double oekf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Oekf)]);
  EXPECT_LE(oekf, 1.05 * kf);
}

// Skids: the foot slides a few cm just after heel strike while the detector
// still declares stance, a wrong zero-velocity measurement (algorithms.md
// 8.1). The KF pins the foot; the OEKF's slide test (OekfConfig::slideTest)
// sees the run of clipped innovations the IMU's own acceleration explains,
// rolls back and coasts through the slide on the INS.
TEST(PaperRoute, OekfBeatsKfWithSkids) {
  const Summary s = runSeeds(sim::FaultConfig::parse("skids=4"), 10, true);
  const double kf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Kf)]);
  const double oekf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Oekf)]);
  // Issue 2's target was 0.7 x (met at 0.18 x with the slide test at 6 sigma
  // of the old process noise). With issue 12's real-foot process noise and
  // the slide test's refractory time, chosen on the robustness suite's tune
  // half (docs/decisions.md), it is 0.75 x: guarded here, not the target.
  EXPECT_LE(oekf, 0.85 * kf);
}

// The slide test sums its window's innovations (slideOnsetSeconds), so it
// sees a skid at any rate: a per-sample gate never fires at 1 kHz, where
// each update sees only a*dt.
TEST(PaperRoute, OekfBeatsKfWithSkidsAtHigherRates) {
  for (const double rate : {400.0, 1000.0}) {
    const Summary s = runSeeds(sim::FaultConfig::parse("skids=4"), 10, false, rate);
    const double kf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Kf)]);
    const double oekf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Oekf)]);
    std::printf("skids=4 at %.0f Hz: median 2D RMSE kf %.4f oekf %.4f m (%.2f x)\n", rate, kf, oekf,
                oekf / kf);
    EXPECT_LE(oekf, 0.9 * kf) << rate << " Hz";  // measured 0.82 x at both (README "Accuracy")
  }
}

// Spikes (single-sample sensor glitches in stance) are removed before any
// estimator sees them (PipelineConfig::impulse): left in, they break the
// detector's stance and leave a velocity error no update corrects. What
// remains between KF and OEKF is the skids.
TEST(PaperRoute, OekfWithSpikesAndSkids) {
  const Summary s = runSeeds(sim::FaultConfig::parse("spikes=6,skids=4"), 10, true);
  const double kf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Kf)]);
  const double oekf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Oekf)]);
  EXPECT_LE(oekf, 0.9 * kf);  // see OekfBeatsKfWithSkids
  EXPECT_LT(oekf, 0.07);
}

// Spikes alone: the impulse rejection serves every estimator alike, so the
// OEKF stays with the KF, and both stay near the clean walk's error.
TEST(PaperRoute, SpikesAreRejectedBeforeTheFilters) {
  const Summary s = runSeeds(sim::FaultConfig::parse("spikes=6"), 10, false);
  const double kf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Kf)]);
  const double oekf = median(s.rmse2d[static_cast<std::size_t>(EstimatorId::Oekf)]);
  std::printf("spikes=6: median 2D RMSE kf %.4f oekf %.4f m\n", kf, oekf);
  EXPECT_LE(oekf, 1.05 * kf);
  EXPECT_LT(oekf, 0.03);
}

}  // namespace
}  // namespace footnav
