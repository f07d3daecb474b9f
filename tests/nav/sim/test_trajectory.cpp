// The simulator's truth is physically consistent: analytic derivatives match
// numeric ones, the ideal IMU integrates back to the truth (< 1 mm), stances
// are exactly still, the route is walked as specified.
#include "nav/sim/gait_plan.hpp"
#include "nav/sim/simulator.hpp"
#include "nav/sim/trajectory.hpp"
#include "test_sim_helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace footnav::sim {
namespace {

SimConfig idealConfig(const std::string& route = "paper", double rate = 100.0) {
  SimConfig c;
  c.route = route;
  c.rateHz = rate;
  c.noise = NoiseModel::ideal();
  return c;
}

TEST(SimTrajectory, AnalyticDerivativesMatchNumeric) {
  for (bool running : {false, true}) {
    GaitConfig g;
    g.running = running;
    g.mountRollDeg = 3.0;
    g.mountPitchDeg = -5.0;
    const auto plan = planFootfalls(namedRoute("paper"), g);
    const Quat mount = Quat(Eigen::AngleAxisd(-5.0 * kDegToRad, Vec3::UnitY())) *
                       Quat(Eigen::AngleAxisd(3.0 * kDegToRad, Vec3::UnitX()));
    const Trajectory traj(planPhases(plan, g, 2.0), mount);
    const testing::DerivativeErrors e = testing::derivativeErrors(traj, 0.0371);
    EXPECT_LT(e.v, 1e-6) << "running=" << running;
    EXPECT_LT(e.a, 1e-4) << "running=" << running;
    EXPECT_LT(e.w, 1e-5) << "running=" << running;
  }
}

TEST(SimTrajectory, IdealImuIntegratesBackToTruthWithRk4) {
  // 2 kHz samples, RK4 with 1 ms steps (the odd samples are the half steps).
  const SimResult r = simulate(idealConfig("paper", 2000.0));
  ASSERT_EQ(r.states.size(), r.log.samples.size());
  testing::NavState s0{r.states[0].p, r.states[0].v, r.states[0].q};
  std::vector<std::size_t> at;
  const auto nav = testing::integrateRk4(r.log.samples, s0, at);
  double worst = 0.0;
  double worstAtt = 0.0;
  for (std::size_t i = 0; i < nav.size(); ++i) {
    const TruthState& tr = r.states[at[i]];
    worst = std::max(worst, (nav[i].p - tr.p).norm());
    worstAtt = std::max(worstAtt, tr.q.angularDistance(nav[i].q));
  }
  std::ostringstream os;
  os << worst;
  RecordProperty("rk4_max_position_error_m", os.str());
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worstAtt, 1e-6);
  EXPECT_GT(r.log.samples.back().t, 18.0);
}

TEST(SimTrajectory, MidpointMechanizationConvergesAtSecondOrder) {
  // algorithms.md 2.1 mid-point scheme on the ideal IMU, no ZUPT, whole paper
  // walk. Its own discretization error shrinks as dt^2 (a consistent truth);
  // at 4 kHz it is under a millimetre (at 1 kHz about 1 cm, at 100 Hz 1 m).
  std::vector<double> worst;
  for (double rate : {1000.0, 4000.0}) {
    const SimResult r = simulate(idealConfig("paper", rate));
    testing::NavState s0{r.states[0].p, r.states[0].v, r.states[0].q};
    const auto nav = testing::integrateMidpoint(r.log.samples, s0);
    double w = 0.0;
    for (std::size_t i = 0; i < nav.size(); ++i) w = std::max(w, (nav[i].p - r.states[i].p).norm());
    worst.push_back(w);
  }
  EXPECT_LT(worst[1], 1e-3);
  EXPECT_NEAR(worst[0] / worst[1], 16.0, 3.0);
}

TEST(SimTrajectory, MidpointErrorPerSwingAt100HzIsAFewMillimetres) {
  // What a 100 Hz filter meets: restarted from the truth at each swing's start,
  // the 2.1 scheme lands within 3 mm of the true footfall.
  const SimResult r = simulate(idealConfig());
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < r.stanceIntervals.size(); ++i) {
    const auto k0 = static_cast<std::size_t>(std::floor(r.stanceIntervals[i].second * 100.0));
    const auto k1 = static_cast<std::size_t>(std::ceil(r.stanceIntervals[i + 1].first * 100.0));
    const std::vector<ImuSample> swing(r.log.samples.begin() + static_cast<std::ptrdiff_t>(k0),
                                       r.log.samples.begin() + static_cast<std::ptrdiff_t>(k1) + 1);
    const auto nav =
        testing::integrateMidpoint(swing, {r.states[k0].p, r.states[k0].v, r.states[k0].q});
    worst = std::max(worst, (nav.back().p - r.states[k1].p).norm());
  }
  EXPECT_LT(worst, 3e-3);
  EXPECT_GT(worst, 1e-4);  // the scheme's own error, not zero: the swing is fast
}

TEST(SimTrajectory, StanceIsExactlyStillAndReadsGravity) {
  SimConfig c = idealConfig();
  c.gait.mountRollDeg = 4.0;  // tilted mount: gravity is rotated into the body
  c.gait.mountPitchDeg = -3.0;
  const SimResult r = simulate(c);
  ASSERT_EQ(r.stanceIntervals.size(), 13u);
  std::size_t stanceSamples = 0;
  for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
    const ImuSample& s = r.log.samples[k];
    const TruthState& tr = r.states[k];
    bool inStance = false;
    for (const auto& [t0, t1] : r.stanceIntervals) inStance = inStance || (s.t >= t0 && s.t <= t1);
    if (!inStance) continue;
    ++stanceSamples;
    const Vec3 g = tr.q.conjugate() * Vec3(0.0, 0.0, kStandardGravity);
    EXPECT_LT((s.acc - g).norm(), 1e-12) << "t=" << s.t;
    EXPECT_EQ(s.gyr, Vec3::Zero()) << "t=" << s.t;
    EXPECT_EQ(tr.v, Vec3::Zero());
    EXPECT_EQ(tr.p.z(), 0.0);
    EXPECT_NEAR(s.acc.norm(), kStandardGravity, 1e-12);
  }
  EXPECT_GT(stanceSamples, r.log.samples.size() / 2);
  // The IMU's tilt is only the mount: roll 4, pitch -3 deg.
  const Vec3 f0 = r.log.samples[0].acc;
  EXPECT_NEAR(std::atan2(f0.y(), f0.z()) * kRadToDeg, 4.0, 1e-9);
}

TEST(SimTrajectory, SwingLooksLikeWalking) {
  const SimResult r = simulate(idealConfig());
  double maxSpeed = 0.0;
  double maxLift = 0.0;
  double maxPitch = 0.0;
  double maxGyr = 0.0;
  double maxAcc = 0.0;
  for (const TruthState& s : r.states) {
    maxSpeed = std::max(maxSpeed, s.v.norm());
    maxLift = std::max(maxLift, s.p.z());
    const Vec3 x = s.q * Vec3::UnitX();
    maxPitch = std::max(maxPitch, -std::asin(x.z()) * kRadToDeg);
    maxGyr = std::max(maxGyr, s.gyr.cwiseAbs().maxCoeff());
    maxAcc = std::max(maxAcc, s.acc.cwiseAbs().maxCoeff());
  }
  EXPECT_GT(maxSpeed, 3.0);
  EXPECT_LT(maxSpeed, 4.0);
  EXPECT_NEAR(maxLift, 0.10, 0.005);
  EXPECT_NEAR(maxPitch, 35.0, 1.0);
  // The default walk stays inside Table 1's ranges (nothing saturates).
  EXPECT_LT(maxGyr, 450.0 * kDegToRad);
  EXPECT_LT(maxAcc, 50.0);
}

TEST(SimTrajectory, PaperRouteFootfallsLandOnWaypoints) {
  const GaitConfig g;
  const auto route = namedRoute("paper");
  const FootfallPlan plan = planFootfalls(route, g);
  ASSERT_EQ(plan.footfalls.size(), 13u);  // 3 + 5 + 4 strides
  const std::vector<std::size_t> atWaypoint{0, 3, 8, 12};
  for (std::size_t i = 0; i < route.size(); ++i) {
    const Vec3 p = plan.footfalls[atWaypoint[i]].pos;
    EXPECT_EQ(p.x(), route[i].x);
    EXPECT_EQ(p.y(), route[i].y);
  }
  // Straight on between corners, half the turn on the corner's stance.
  EXPECT_NEAR(plan.footfalls[0].yawOut * kRadToDeg, 160.974394, 1e-6);
  const double in = std::atan2(1.0, -2.9);
  const double out = std::atan2(2.05, 3.94);
  EXPECT_NEAR(plan.footfalls[3].yawIn, wrapPi(in + 0.5 * wrapPi(out - in)), 1e-12);
}

TEST(SimTrajectory, RouteEndsStillAtTheLastWaypoint) {
  for (const std::string& name : routeNames()) {
    const SimResult r = simulate(idealConfig(name));
    const auto route = namedRoute(name);
    const TruthPoint& first = r.truth.front();
    const TruthPoint& last = r.truth.back();
    EXPECT_EQ(first.p, Vec3(route.front().x, route.front().y, 0.0)) << name;
    EXPECT_NEAR((last.p - Vec3(route.back().x, route.back().y, 0.0)).norm(), 0.0, 1e-12) << name;
    EXPECT_NEAR(r.stanceIntervals.back().second, r.log.samples.back().t, 1e-9) << name;
    const double lastStill = r.stanceIntervals.back().second - r.stanceIntervals.back().first;
    EXPECT_GE(lastStill, 2.0 - 1e-9);
    EXPECT_LE(lastStill, 2.01 + 1e-9);
    EXPECT_NEAR(r.stanceIntervals.front().second, 2.0, 1e-12);
    EXPECT_EQ(r.route.size(), route.size());
  }
}

TEST(SimTrajectory, PaperWalkHasRealisticDuration) {
  const SimResult r = simulate(idealConfig());
  const double dur = r.log.samples.back().t;
  EXPECT_GT(dur, 18.0);
  EXPECT_LT(dur, 26.0);
  EXPECT_EQ(r.log.samples.size(), static_cast<std::size_t>(std::lround(dur * 100)) + 1);
  double path = 0.0;
  for (std::size_t i = 1; i < r.truth.size(); ++i) {
    path += (r.truth[i].p - r.truth[i - 1].p).head<2>().norm();
  }
  EXPECT_NEAR(path, 10.605, 0.01);
}

TEST(SimTrajectory, RunningMiddleThirdHasShorterStancesAndFasterSwings) {
  SimConfig c = idealConfig("corridor");
  c.gait.running = true;
  const SimResult run = simulate(c);
  const SimResult walk = simulate(idealConfig("corridor"));
  EXPECT_LT(run.log.samples.back().t, walk.log.samples.back().t);
  double shortest = 1e9;
  for (const auto& [t0, t1] : run.stanceIntervals) shortest = std::min(shortest, t1 - t0);
  EXPECT_NEAR(shortest, c.gait.runStrideTime * c.gait.runStanceFraction, 1e-9);
  double maxRun = 0.0;
  double maxWalk = 0.0;
  for (const auto& s : run.states) maxRun = std::max(maxRun, s.v.norm());
  for (const auto& s : walk.states) maxWalk = std::max(maxWalk, s.v.norm());
  EXPECT_GT(maxRun, 1.2 * maxWalk);
  EXPECT_NEAR((run.truth.back().p - Vec3::Zero()).norm(), 0.0, 1e-12);
}

TEST(SimTrajectory, TurnInPlacePivotsWithoutMoving) {
  SimConfig c = idealConfig();
  c.gait.turnInPlaceSeconds = 1.0;
  const SimResult r = simulate(c);
  // Two extra stances and a pivot per corner.
  EXPECT_EQ(r.stanceIntervals.size(), 13u + 2u);
  double maxGyr = 0.0;
  for (const auto& s : r.states) maxGyr = std::max(maxGyr, s.gyr.cwiseAbs().maxCoeff());
  EXPECT_LT(maxGyr, 450.0 * kDegToRad);
  EXPECT_NEAR((r.truth.back().p - Vec3(0.1, 2.6, 0.0)).norm(), 0.0, 1e-12);
}

TEST(SimTrajectory, LapsRepeatTheRoute) {
  SimConfig c = idealConfig("square");
  c.laps = 3;
  const SimResult r = simulate(c);
  EXPECT_EQ(r.route.size(), 13u);
  EXPECT_NEAR(r.truth.back().p.norm(), 0.0, 1e-12);
  c.route = "paper";  // open: there and back again
  const SimResult p = simulate(c);
  EXPECT_NEAR((p.truth.back().p - Vec3(0.1, 2.6, 0.0)).norm(), 0.0, 1e-12);
  EXPECT_EQ(metaValue(p.log.meta, "laps"), "3");
}

TEST(SimTrajectory, YawOfTheFootIsReportedWrapped) {
  const SimResult r = simulate(idealConfig("corridor"));
  EXPECT_NEAR(r.truth.front().yawDeg, 0.0, 1e-12);
  EXPECT_NEAR(std::abs(r.truth.back().yawDeg), 180.0, 1e-9);
  for (const TruthPoint& t : r.truth) {
    EXPECT_GT(t.yawDeg, -180.0);
    EXPECT_LE(t.yawDeg, 180.0);
  }
}

}  // namespace
}  // namespace footnav::sim
