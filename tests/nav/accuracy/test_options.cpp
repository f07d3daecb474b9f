// The optional measurements: magnetometer heading aiding (gated against
// indoor disturbances) and stance position hold, on the simulated paper walk.
#include "accuracy_util.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace footnav
