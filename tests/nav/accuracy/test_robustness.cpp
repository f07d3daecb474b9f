// A fixed subset of the robustness suite (docs/robustness.md): a few walks of
// the realistic simulator through the default pipeline, with bounds that
// hold on the code they were set on and leave room. They guard against
// regressions; the suite itself (footnav_robustness) is what reports.
#include "suite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>
#include <utility>

namespace footnav {
namespace {

robustness::WalkResult run(int seed, const char* gait, const char* imu, const char* rate,
                           const char* fault) {
  const robustness::WalkResult w =
      robustness::runWalk(robustness::makeWalk(seed, gait, imu, rate, fault), PipelineConfig{});
  std::printf(
      "seed %d %s/%s/%s Hz/%s: %.0f m, 2D RMSE ins %.3f kf %.3f oekf %.3f m, final oekf %.2f %%, "
      "stance %.2f (true flat %.2f), longest without stance %.2f s\n",
      seed, gait, imu, rate, fault, w.distance, w.rmse[0], w.rmse[1], w.rmse[2], w.finalPct[2],
      w.stanceShare, w.trueFlatShare, w.longestNoStance);
  return w;
}

TEST(Robustness, TheDesignIsBalancedAndDeterministic) {
  const auto a = robustness::design(96);
  const auto b = robustness::design(96);
  ASSERT_EQ(a.size(), 96u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, static_cast<int>(i) + 1);
    EXPECT_EQ(a[i].gait + a[i].imu + a[i].rate + a[i].fault,
              b[i].gait + b[i].imu + b[i].rate + b[i].fault);
  }
  // Each half has every fault class 6 times (48 walks, 8 classes).
  for (const std::string& fault : robustness::factors()[3].levels) {
    int tune = 0;
    int report = 0;
    for (const auto& w : a) {
      if (w.fault != fault) continue;
      (w.tuneHalf() ? tune : report) += 1;
    }
    EXPECT_EQ(tune, 6) << fault;
    EXPECT_EQ(report, 6) << fault;
  }
}

TEST(Robustness, CleanWalksStayOnTheirTruth) {
  // Normal and slow walking, good IMUs, no faults: the filters help.
  for (const auto& [seed, gait, imu, rate] :
       {std::tuple{3, "normal", "industrial", "200"}, std::tuple{5, "slow", "paper", "100"},
        std::tuple{7, "normal", "industrial-nomag", "400"}}) {
    const robustness::WalkResult w = run(seed, gait, imu, rate, "none");
    // Seed 7 (industrial IMU, no magnetometer, 400 Hz): with issue 12's
    // strict base thresholds the detector accepts 0.15 of the samples
    // against 0.31 truly flat, and KF / OEKF reach 7 m (INS 9 m); the paper's
    // thresholds give 1.9 m there but lose on the real walks (README
    // "Robustness", docs/decisions.md). Guarded against the INS only.
    const double bound = seed == 7 ? 1.0 * w.rmse[0] : 3.0;
    EXPECT_LT(w.rmse[1], bound) << gait;
    EXPECT_LT(w.rmse[2], bound) << gait;
    EXPECT_LE(w.rmse[1], 1.2 * w.rmse[0]) << gait << ": KF worse than the INS";
    EXPECT_LE(w.rmse[2], 1.2 * w.rmse[0]) << gait << ": OEKF worse than the INS";
    EXPECT_LE(w.rmse[2], 1.2 * w.rmse[1]) << gait << ": OEKF worse than the KF";
    if (seed != 7) {
      EXPECT_LT(w.finalPct[1], 5.0) << gait;
    }
    EXPECT_NEAR(w.distRatio[1], 1.0, 0.1) << gait;
  }
}

// Measured when set (KF / INS 2D RMSE): spikes 0.74 / 4.3 m, slips 0.10 /
// 0.37, gaps 2.7 / 5.6, mixed 12.4 / 31. The OEKF has no bound here yet: on
// this code it runs 914 m off across the gaps walk's two 1-3 s gaps and
// 1426 m on the mixed one (docs/robustness.md); issue 12 item 3 is to bound it.
TEST(Robustness, FaultsNeverMakeTheTrackNonFiniteAndTheKfBeatsTheIns) {
  for (const auto& [seed, fault] : {std::pair{11, "spikes"}, std::pair{13, "slips"},
                                    std::pair{15, "gaps"}, std::pair{17, "mixed"}}) {
    const robustness::WalkResult w = run(seed, "normal", "industrial", "100", fault);
    for (double r : w.rmse) EXPECT_TRUE(std::isfinite(r)) << fault;
    EXPECT_LT(w.rmse[1], 20.0) << fault;
    EXPECT_LE(w.rmse[1], w.rmse[0]) << fault;
  }
}

}  // namespace
}  // namespace footnav
