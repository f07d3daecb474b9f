// Named routes, custom waypoints and config validation.
#include "nav/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace footnav::sim {
namespace {

std::string simError(const SimConfig& c) {
  try {
    (void)simulate(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(SimRoutes, NamedRoutes) {
  EXPECT_EQ(routeNames(), (std::vector<std::string>{"paper", "square", "corridor"}));
  const auto paper = namedRoute("paper");
  ASSERT_EQ(paper.size(), 4u);
  EXPECT_EQ(paper[0].x, 0.0);
  EXPECT_EQ(paper[0].y, 2.5);
  EXPECT_EQ(paper[1].x, -2.9);
  EXPECT_EQ(paper[2].y, 5.55);
  EXPECT_EQ(paper[3].x, 0.1);
  EXPECT_EQ(paper[3].y, 2.6);
  EXPECT_EQ(paper[0].label, "start");
  const auto square = namedRoute("square");
  EXPECT_EQ(square.size(), 5u);
  EXPECT_EQ(square.front().x, square.back().x);
  EXPECT_EQ(namedRoute("corridor")[1].x, 30.0);
}

TEST(SimRoutes, UnknownRouteListsTheNames) {
  try {
    (void)namedRoute("mall");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"mall\""), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("paper, square, corridor"), std::string::npos);
  }
  SimConfig c;
  c.route = "mall";
  EXPECT_THROW((void)simulate(c), std::invalid_argument);
}

TEST(SimRoutes, CustomWaypointsAreWalked) {
  SimConfig c;
  c.noise = NoiseModel::ideal();
  c.waypoints = {{1.0, 1.0, "a"}, {1.0, 1.0, "dup"}, {4.0, 5.0, "b"}};
  const SimResult r = simulate(c);
  EXPECT_EQ(r.route.size(), 2u);  // the repeated point is dropped
  EXPECT_EQ(metaValue(r.log.meta, "route"), "custom");
  EXPECT_EQ(r.truth.front().p, Vec3(1.0, 1.0, 0.0));
  EXPECT_NEAR((r.truth.back().p - Vec3(4.0, 5.0, 0.0)).norm(), 0.0, 1e-12);
  c.route = "hall-b";  // e.g. the checkpoint file's name
  EXPECT_EQ(metaValue(simulate(c).log.meta, "route"), "hall-b");
  EXPECT_NEAR(r.truth.back().yawDeg, std::atan2(4.0, 3.0) * kRadToDeg, 1e-9);
  // 5 m at 0.88 m per stride: 6 strides, 7 stance intervals.
  EXPECT_EQ(r.stanceIntervals.size(), 7u);
}

TEST(SimRoutes, ShortRouteStillGetsOneStride) {
  SimConfig c;
  c.waypoints = {{0.0, 0.0, ""}, {0.2, 0.0, ""}};
  const SimResult r = simulate(c);
  EXPECT_EQ(r.stanceIntervals.size(), 2u);
  EXPECT_NEAR(r.truth.back().p.x(), 0.2, 1e-12);
}

TEST(SimRoutes, BadConfigsAreRefusedByName) {
  SimConfig c;
  c.waypoints = {{0.0, 0.0, ""}};
  EXPECT_NE(simError(c).find("at least two distinct waypoints (got 1)"), std::string::npos);
  c.waypoints = {{0.0, 0.0, ""}, {std::nan(""), 1.0, ""}};
  EXPECT_NE(simError(c).find("waypoint 2"), std::string::npos);
  c = {};
  c.rateHz = 0.0;
  EXPECT_NE(simError(c).find("rateHz"), std::string::npos);
  c = {};
  c.gait.stanceFraction = 1.0;
  EXPECT_NE(simError(c).find("stanceFraction"), std::string::npos);
  c = {};
  c.stillSeconds = -1.0;
  EXPECT_NE(simError(c).find("stillSeconds"), std::string::npos);
  c = {};
  c.noise.accNoiseDensity = -1.0;
  EXPECT_NE(simError(c).find("noise"), std::string::npos);
  c = {};
  c.laps = 0;
  EXPECT_NE(simError(c).find("laps"), std::string::npos);
}

TEST(SimRoutes, OtherRatesAndNoStillPeriods) {
  SimConfig c;
  c.rateHz = 60.0;
  c.stillSeconds = 0.0;
  const SimResult r = simulate(c);
  EXPECT_EQ(metaValue(r.log.meta, "rate_hz"), "60");
  EXPECT_NEAR(r.log.samples[1].t, 1.0 / 60.0, 1e-15);
  EXPECT_NEAR((r.truth.back().p - Vec3(0.1, 2.6, 0.0)).norm(), 0.0, 1e-12);
  // No still start (a zero-length still is no interval); the end still is at most one sample.
  EXPECT_GT(r.stanceIntervals.front().first, 0.0);
  EXPECT_LE(r.stanceIntervals.back().second - r.stanceIntervals.back().first, 1.0 / 60.0 + 1e-12);
  EXPECT_GE(r.stanceIntervals.size(), 11u);
}

}  // namespace
}  // namespace footnav::sim
