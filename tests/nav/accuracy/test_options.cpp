// The optional measurements: magnetometer heading aiding (gated against
// indoor disturbances) and stance position hold, on the simulated paper walk.
#include "accuracy_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace footnav {
namespace {
using testing::median;

double medianOekf(const std::string& faults, const PipelineConfig& cfg, sim::GaitConfig gait = {},
                  int laps = 1) {
  std::vector<double> v;
  for (int seed = 1; seed <= 6; ++seed) {
    sim::SimConfig sc;
    sc.seed = static_cast<std::uint64_t>(seed);
    sc.faults = sim::FaultConfig::parse(faults);
    sc.gait = gait;
    sc.laps = laps;
    sc.route = "square";
    const auto e = testing::scoreSim(sim::simulate(sc), cfg);
    v.push_back(e[static_cast<std::size_t>(EstimatorId::Oekf)].rmse2d);
  }
  return median(v);
}

TEST(Options, MagneticAidingHoldsHeadingOnLongWalks) {
  PipelineConfig on;
  PipelineConfig off;
  off.magAiding.enabled = false;
  const double withAid = medianOekf("", on, {}, 4);
  const double without = medianOekf("", off, {}, 4);
  std::printf("square x4 (160 m): OEKF 2D RMSE with heading aiding %.3f m, without %.3f m\n",
              withAid, without);
  EXPECT_LT(withAid, without);
}

TEST(Options, DisturbedFieldCannotDragTheHeading) {
  PipelineConfig cfg;
  const double clean = medianOekf("", cfg, {}, 4);
  const double disturbed = medianOekf("mag=6,mag_ut=40", cfg, {}, 4);
  std::printf("square x4: OEKF 2D RMSE clean field %.3f m, 6 disturbances of 40 uT %.3f m\n", clean,
              disturbed);
  EXPECT_LT(disturbed, 1.5 * clean + 0.01);
  // Without the gates the same disturbances do drag it: the gates are what helps.
  PipelineConfig open = cfg;
  open.magAiding.fieldTolerance = 10.0;
  open.magAiding.dipToleranceDeg = 90.0;
  open.magAiding.innovationGateDeg = 180.0;
  const double ungated = medianOekf("mag=6,mag_ut=40", open, {}, 4);
  std::printf("square x4: the same without the magnetic gates %.3f m\n", ungated);
  EXPECT_GT(ungated, 1.5 * disturbed);
}

TEST(Options, StancePositionHoldKeepsTheTrackSane) {
  PipelineConfig cfg;
  cfg.kf.positionHold = true;
  const double hold = medianOekf("", cfg);
  const double plain = medianOekf("", PipelineConfig{});
  std::printf("square: OEKF 2D RMSE with stance position hold %.4f m, without %.4f m\n", hold,
              plain);
  EXPECT_LT(hold, 2.0 * plain + 0.01);
}

TEST(Options, RunningIsTracked) {
  sim::GaitConfig gait;
  gait.running = true;
  const double run = medianOekf("", PipelineConfig{}, gait);
  std::printf("square with a running third: OEKF 2D RMSE %.4f m\n", run);
  EXPECT_LT(run, 0.2);
}

TEST(Options, AHeadingTheFilterLostIsTakenBack) {
  // The start heading given 60 deg wrong while the field says otherwise: the
  // innovation gate refuses every heading, so the filters used to keep the
  // wrong one for the whole walk. After recoverySeconds of refusals at every
  // stance, the filter's own heading is taken to be the lost one.
  sim::SimConfig sc;
  sc.seed = 3;
  sc.laps = 2;
  sc.route = "square";
  const sim::SimResult w = sim::simulate(sc);
  StartPose start;
  start.position = w.truth.front().p;
  start.headingDeg = w.truth.front().yawDeg + 60.0;
  // The OEKF's heading error over the last lap.
  const auto lastLapYawError = [&](const PipelineConfig& cfg) {
    Pipeline p(cfg, start, w.log.rateHz);
    std::vector<NavEpoch> out;
    p.push(std::span<const ImuSample>(w.log.samples), out);
    p.finish(out);
    double worst = 0.0;
    std::size_t k = 0;
    for (const NavEpoch& e : out) {
      while (k + 1 < w.truth.size() && w.truth[k + 1].t <= e.t) ++k;
      if (e.t < 0.5 * w.truth.back().t) continue;
      const double yaw = yawOf(e.est[static_cast<std::size_t>(EstimatorId::Oekf)].q) * kRadToDeg;
      worst = std::max(worst, std::abs(std::remainder(yaw - w.truth[k].yawDeg, 360.0)));
    }
    return worst;
  };
  PipelineConfig never;
  never.magAiding.recoverySeconds = 0.0;
  const double recovered = lastLapYawError(PipelineConfig{});
  const double kept = lastLapYawError(never);
  std::printf(
      "square x2, start heading 60 deg off: OEKF heading error over the second lap at "
      "most %.1f deg (recovery after %.0f s), %.1f deg without\n",
      recovered, PipelineConfig{}.magAiding.recoverySeconds, kept);
  EXPECT_LT(recovered, 10.0);
  EXPECT_GT(kept, 40.0);
  // And a field that is right never triggers it: the clean walk is unchanged.
  EXPECT_NEAR(medianOekf("", PipelineConfig{}), medianOekf("", never), 1e-9);
}

TEST(Options, AFastWalksShortStancesGetHeadings) {
  // A fast walk's stances are shorter than minStanceSeconds plus the time to
  // take a heading: the settle time shrinks to 4/5 of the walker's recent
  // stances, so the heading still comes, late in each stance.
  sim::SimConfig sc;
  sc.seed = 2;
  sc.route = "square";
  sc.laps = 2;
  sc.gait = sim::GaitConfig::forSpeed(2.0);
  const sim::SimResult w = sim::simulate(sc);
  StartPose start;
  start.position = w.truth.front().p;
  Pipeline p(PipelineConfig{}, start, w.log.rateHz);
  std::vector<NavEpoch> out;
  p.push(std::span<const ImuSample>(w.log.samples), out);
  p.finish(out);
  std::size_t aided = 0;
  std::size_t stances = 0;
  std::size_t longStances = 0;
  std::size_t run = 0;
  const auto minRun = static_cast<std::size_t>(
      std::lround((PipelineConfig{}.magAiding.minStanceSeconds + 0.1) * w.log.rateHz));
  for (const NavEpoch& e : out) {
    aided += e.info[static_cast<std::size_t>(EstimatorId::Kf)].headingAided ? 1 : 0;
    if (e.detector.stance) {
      ++run;
    } else if (run > 0) {
      ++stances;
      longStances += run >= minRun ? 1 : 0;
      run = 0;
    }
  }
  std::printf(
      "fast square x2: %zu stances, %zu of them long enough for the fixed settle time; "
      "%zu heading updates\n",
      stances, longStances, aided);
  ASSERT_GT(stances, 40u);
  EXPECT_LT(longStances * 2, stances);  // the fixed settle time would miss most stances
  EXPECT_GT(aided, stances / 3);        // against at most a few before
}

}  // namespace
}  // namespace footnav
