// The realism effects (docs/simulator.md): heel-to-toe roll, stance
// micro-motion, heel-strike shock, sensor scale/misalignment/g-sensitivity,
// speed presets, stairs; the truth stays consistent with what the IMU reads.
#include "nav/sim/gait_plan.hpp"
#include "nav/sim/simulator.hpp"
#include "nav/sim/trajectory.hpp"
#include "test_sim_helpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace footnav::sim {
namespace {

SimConfig realistic(const std::string& gait, double rate, bool ideal) {
  SimConfig c;
  c.route = "paper";
  c.rateHz = rate;
  c.gait = GaitConfig::preset(gait);
  c.gait.mountRollDeg = 3.0;
  c.gait.mountPitchDeg = -4.0;
  if (ideal) c.noise = NoiseModel::ideal();
  return c;
}

TEST(SimRealism, AnalyticDerivativesMatchNumericWithRollAndMicroMotion) {
  for (const char* name : {"normal", "run", "stairs-down"}) {
    GaitConfig g = GaitConfig::preset(name);
    g.mountRollDeg = 3.0;
    auto phases = planPhases(planFootfalls(namedRoute("paper"), g), g, 2.0);
    addStanceMotion(phases, g, 7, 99);
    const Trajectory traj(std::move(phases), Quat::Identity());
    const testing::DerivativeErrors e = testing::derivativeErrors(traj, 0.00713);
    // Continuity: never faster than a fast foot between two samples 7 ms apart.
    double worstP = 0.0;
    for (double t = 0.007; t < traj.duration(); t += 0.00713) {
      worstP = std::max(worstP, (traj.at(t).p - traj.at(t - 0.007).p).norm() / 0.007);
    }
    EXPECT_LT(e.v, 1e-6) << name;
    EXPECT_LT(e.a, 1e-4) << name;
    EXPECT_LT(e.w, 1e-5) << name;
    EXPECT_LT(worstP, 12.0) << name << ": the position jumps (m/s over 7 ms)";
  }
}

TEST(SimRealism, IdealImuIntegratesBackToTruthWithEveryEffect) {
  // The shock rings the sensor only (net velocity change zero, a displacement
  // of < 3 mm the truth does not carry); everything else is in the truth.
  for (const char* name : {"normal", "fast", "stairs-up"}) {
    SimConfig c = realistic(name, 4000.0, true);
    c.gait.shockG = 0.0;
    c.gait.shockRateDps = 0.0;
    const SimResult r = simulate(c);
    testing::NavState s0{r.states[0].p, r.states[0].v, r.states[0].q};
    std::vector<std::size_t> at;
    const auto nav = testing::integrateRk4(r.log.samples, s0, at);
    double worst = 0.0;
    double worstAtt = 0.0;
    for (std::size_t i = 0; i < nav.size(); ++i) {
      worst = std::max(worst, (nav[i].p - r.states[at[i]].p).norm());
      worstAtt = std::max(worstAtt, r.states[at[i]].q.angularDistance(nav[i].q));
    }
    // RK4's own error over a 20-40 s walk, shrinking ~9x per halving of the
    // step (stairs-up: 35 mm at 2 kHz, 4 mm at 4 kHz): the truth is consistent.
    EXPECT_LT(worst, 6e-3) << name;
    EXPECT_LT(worstAtt, 1e-5) << name;
  }
}

TEST(SimRealism, ShockRingsWithZeroNetVelocityAndReachesItsPeak) {
  SimConfig c = realistic("normal", 1000.0, true);
  c.gait.shockG = 8.0;
  c.gait.stanceJitterMm = 0.0;
  c.gait.stanceJitterDeg = 0.0;
  const SimResult withShock = simulate(c);
  c.gait.shockG = 0.0;
  c.gait.shockRateDps = 0.0;
  const SimResult without = simulate(c);
  ASSERT_EQ(withShock.log.samples.size(), without.log.samples.size());
  ASSERT_FALSE(withShock.faults.shockTimes.empty());
  double peak = 0.0;
  Vec3 dvSum = Vec3::Zero();  // integral of the extra specific force over one shock
  const double ts = withShock.faults.shockTimes[1];
  for (std::size_t k = 0; k < without.log.samples.size(); ++k) {
    const Vec3 d = withShock.log.samples[k].acc - without.log.samples[k].acc;
    peak = std::max(peak, d.norm());
    const double t = without.log.samples[k].t;
    if (t >= ts && t < ts + 0.2) dvSum += d * 1e-3;
  }
  EXPECT_GT(peak, 3.5 * kStandardGravity);
  EXPECT_LT(peak, 8.2 * kStandardGravity);
  EXPECT_LT(dvSum.norm(), 0.01);  // m/s: the ringing leaves no velocity behind
}

TEST(SimRealism, HeelToToeRollShortensTheFootFlat) {
  const SimResult r = simulate(realistic("normal", 100.0, false));
  ASSERT_EQ(r.stanceIntervals.size(), r.contactIntervals.size());
  const GaitConfig g = GaitConfig::preset("normal");
  for (std::size_t i = 1; i + 1 < r.stanceIntervals.size(); ++i) {
    const double flat = r.stanceIntervals[i].second - r.stanceIntervals[i].first;
    const double contact = r.contactIntervals[i].second - r.contactIntervals[i].first;
    EXPECT_NEAR(contact, g.strideTime * g.stanceFraction, 1e-9);
    EXPECT_NEAR(flat / contact, 1.0 - g.loadingFraction - g.heelRiseFraction, 1e-9);
  }
}

TEST(SimRealism, SpeedPresetsFollowTheGaitRelations) {
  const GaitConfig normal = GaitConfig::forSpeed(1.3);
  EXPECT_GT(normal.strideTime, 1.0);
  EXPECT_LT(normal.strideTime, 1.2);
  EXPECT_NEAR(normal.strideLength / normal.strideTime, 1.3, 1e-12);
  EXPECT_NEAR(normal.stanceFraction, 0.62, 0.01);
  EXPECT_GT(GaitConfig::forSpeed(0.5).strideTime, GaitConfig::forSpeed(2.0).strideTime);
  EXPECT_THROW((void)GaitConfig::forSpeed(3.5), std::invalid_argument);
  EXPECT_TRUE(GaitConfig::preset("paper") == GaitConfig{});
  EXPECT_THROW((void)GaitConfig::preset("hop"), std::invalid_argument);
}

TEST(SimRealism, StairsClimbPerStride) {
  const SimResult r = simulate(realistic("stairs-up", 100.0, true));
  const double strides = static_cast<double>(r.stanceIntervals.size() - 1);
  EXPECT_NEAR(r.truth.back().p.z() - r.truth.front().p.z(), 0.34 * strides, 0.02);
}

TEST(SimRealism, ConsumerPresetHasItsRangesAndItsErrors) {
  const NoiseModel n = NoiseModel::consumer();
  EXPECT_NEAR(n.accRange / kStandardGravity, 16.0, 1e-12);
  EXPECT_NEAR(n.gyrRange * kRadToDeg, 2000.0, 1e-9);
  EXPECT_EQ(NoiseModel::preset("consumer").name(), "consumer");
  EXPECT_EQ(NoiseModel::preset("industrial").name(), "industrial");
  EXPECT_EQ(NoiseModel::paper().name(), "paper");
  // Scale factor and misalignment: the still IMU's gravity reading has a
  // norm off by the scale errors, per walk.
  SimConfig c = realistic("paper", 100.0, false);
  c.noise = NoiseModel::ideal();
  c.noise.enabled = true;
  c.noise.accScaleFactor = 0.01;
  const SimResult r = simulate(c);
  EXPECT_GT(std::abs(r.log.samples[0].acc.norm() - kStandardGravity), 1e-4);
  EXPECT_LT(std::abs(r.log.samples[0].acc.norm() - kStandardGravity), 0.5);
}

TEST(SimRealism, GSensitivityCouplesSpecificForceIntoTheGyro) {
  SimConfig c = realistic("paper", 100.0, true);
  c.noise.enabled = true;
  c.noise.gyrGSensitivity = 1e-3;  // rad/s per m/s^2: exaggerated to see it
  const SimResult r = simulate(c);
  // Standing still: the gyro reads G * (0, 0, g) only.
  EXPECT_GT(r.log.samples[10].gyr.norm(), 1e-3);
  EXPECT_LT(r.log.samples[10].gyr.norm(), 0.1);
}

}  // namespace
}  // namespace footnav::sim
