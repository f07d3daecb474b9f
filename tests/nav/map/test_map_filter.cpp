// The map estimator (issue 14): wall grid and segment test, the floor-plan
// generator, the particle filter and its smoother on simulated floor plans.
#include "nav/map/floor_gen.hpp"
#include "nav/map/map_filter.hpp"
#include "nav/map/scenario.hpp"
#include "nav/map/wall_grid.hpp"
#include "nav/sim/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace footnav::map {
namespace {

PlanFrame unitFrame(double height) {
  PlanFrame f;
  f.metresPerPixel = 0.1;
  f.originU = 0.0;
  f.originV = height;
  return f;
}

TEST(PlanFrame, RoundTripsAndMatchesTheCalibrationFormula) {
  PlanFrame f;
  f.metresPerPixel = 0.025;
  f.originU = 123.5;
  f.originV = 456.25;
  f.rotationDeg = -12.5;
  const Vec2 px(300.0, 100.0);
  const Vec2 local = f.toLocal(px);
  EXPECT_NEAR((f.toPixel(local) - px).norm(), 0.0, 1e-9);
  // docs/export.md 4: local = R(rot) * s * (u - u0, -(v - v0))
  const double a = -12.5 * kDegToRad;
  const Vec2 m = 0.025 * Vec2(300.0 - 123.5, -(100.0 - 456.25));
  EXPECT_NEAR(local.x(), std::cos(a) * m.x() - std::sin(a) * m.y(), 1e-12);
  EXPECT_NEAR(local.y(), std::sin(a) * m.x() + std::cos(a) * m.y(), 1e-12);
}

TEST(WallGrid, ThresholdAndOutsideTheImage) {
  std::vector<std::uint8_t> grey(10 * 10, 255);
  grey[5 * 10 + 5] = 100;  // pixel (5, 5): below 128 -> wall
  grey[5 * 10 + 6] = 200;  // light grey: floor
  const WallGrid g = WallGrid::fromGrey(10, 10, grey, 128, unitFrame(10));
  EXPECT_EQ(g.wallCells(), 1U);
  EXPECT_TRUE(g.cell(5, 5));
  EXPECT_FALSE(g.cell(6, 5));
  EXPECT_TRUE(g.cell(-1, 0));  // outside: not walkable
  // Pixel (5, 5) covers local x in [0.5, 0.6), y in (0.4, 0.5].
  EXPECT_TRUE(g.wallAt(Vec2(0.55, 0.45)));
  EXPECT_FALSE(g.wallAt(Vec2(0.65, 0.45)));
  EXPECT_TRUE(g.wallAt(Vec2(-0.5, 0.5)));
  EXPECT_TRUE(g.crosses(Vec2(0.2, 0.45), Vec2(0.9, 0.45)));
  EXPECT_FALSE(g.crosses(Vec2(0.2, 0.25), Vec2(0.9, 0.25)));
  EXPECT_TRUE(g.crosses(Vec2(0.2, 0.25), Vec2(1.5, 0.25)));  // leaves the image
  EXPECT_THROW((void)WallGrid::fromGrey(10, 9, grey, 128, unitFrame(10)), std::invalid_argument);
  EXPECT_THROW((void)WallGrid::fromGrey(10, 10, grey, 128, PlanFrame{}), std::invalid_argument);
}

TEST(WallGrid, OnePixelDiagonalWallIsNeverJumped) {
  // A staircase diagonal of single pixels touching only at corners.
  const int n = 40;
  std::vector<std::uint8_t> walls(static_cast<std::size_t>(n * n), 0);
  for (int i = 0; i < n; ++i) walls[static_cast<std::size_t>(i * n + i)] = 1;
  const WallGrid g(n, n, walls, unitFrame(n));
  sim::Rng rng(3, 0);
  for (int k = 0; k < 5000; ++k) {
    // Pixel space: one end above the diagonal (v < u), one below.
    const double u1 = rng.uniform(1.0, 39.0);
    const double v1 = rng.uniform(0.0, u1 - 1.0);
    const double v2 = rng.uniform(1.0, 39.0);
    const double u2 = rng.uniform(0.0, v2 - 1.0);
    const Vec2 a = g.frame().toLocal(Vec2(u1, v1));
    const Vec2 b = g.frame().toLocal(Vec2(u2, v2));
    ASSERT_TRUE(g.crosses(a, b)) << u1 << "," << v1 << " -> " << u2 << "," << v2;
  }
}

TEST(WallGrid, SegmentTestAgreesWithTheGeometry) {
  const SimFloor f = makeFloor("office", 2, 100);
  const PlanImage img = rasterize(f);
  const WallGrid g = WallGrid::fromGrey(img.width, img.height, img.grey, 128, img.frame);
  sim::Rng rng(5, 0);
  int hits = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec2 a(rng.uniform(0.0, f.width), rng.uniform(0.0, f.height));
    const double h = rng.uniform(-kPi, kPi);
    const Vec2 b = a + rng.uniform(0.0, 2.0) * Vec2(std::cos(h), std::sin(h));
    // Deep inside a wall (more than half a pixel from its edge) somewhere on the segment?
    bool geo = false;
    for (int s = 0; s <= 400 && !geo; ++s) {
      const Vec2 p = a + (b - a) * (s / 400.0);
      geo = inWall(f, p.x(), p.y()) && inWall(f, p.x() + 0.03, p.y()) &&
            inWall(f, p.x() - 0.03, p.y()) && inWall(f, p.x(), p.y() + 0.03) &&
            inWall(f, p.x(), p.y() - 0.03);
    }
    if (geo) {
      ++hits;
      ASSERT_TRUE(g.crosses(a, b)) << a.transpose() << " -> " << b.transpose();
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(FloorGen, RoutesGoThroughDoorsNeverThroughWalls) {
  for (const char* kind : {"office", "hall"}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const SimFloor f = makeFloor(kind, seed, 300.0);
      EXPECT_GE(f.routeLength(), 300.0);
      const PlanImage img = rasterize(f);
      const WallGrid g = WallGrid::fromGrey(img.width, img.height, img.grey, 128, img.frame);
      EXPECT_GT(g.wallCells(), 1000U);
      for (std::size_t i = 1; i < f.route.size(); ++i) {
        const Vec2 a(f.route[i - 1].x, f.route[i - 1].y);
        const Vec2 b(f.route[i].x, f.route[i].y);
        ASSERT_FALSE(g.crosses(a, b)) << kind << " seed " << seed << " leg " << i;
      }
    }
  }
  EXPECT_FALSE(makeFloor("office", 1, 300.0).doors.empty());
  EXPECT_THROW((void)makeFloor("castle", 1, 10.0), std::invalid_argument);
}

NavEpoch epochAt(double t, const Vec2& p, double yaw, bool stance) {
  NavEpoch e;
  e.t = t;
  e.detector.stance = stance;
  for (auto& s : e.est) {
    s.p = Vec3(p.x(), p.y(), 0.0);
    s.q = Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  }
  return e;
}

TEST(MapFilter, LosesTheWalkAtAWallAndCountsTheReinitialisation) {
  // A 10 m x 10 m room; the strides walk east straight through its wall.
  const int n = 100;
  std::vector<std::uint8_t> walls(static_cast<std::size_t>(n * n), 0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i < 2 || j < 2 || i >= n - 2 || j >= n - 2 || (i >= 70 && i < 72)) {
        walls[static_cast<std::size_t>(j * n + i)] = 1;
      }
    }
  }
  auto grid = std::make_shared<WallGrid>(n, n, walls, unitFrame(n));
  MapConfig cfg;
  cfg.particles = 200;
  MapStart start;
  start.position = Vec2(5.0, 5.0);
  start.yawDeg = 0.0;
  MapFilter f(grid, cfg, start);
  std::vector<MapPoint> out;
  double t = 0.0;
  for (int k = 0; k <= 6; ++k) {
    const Vec2 p(k * 0.9, 0.0);  // the source's own frame starts at 0
    for (int i = 0; i < 5; ++i) f.push(epochAt(t += 0.1, p, 0.0, true), out);
    for (int i = 0; i < 5; ++i) f.push(epochAt(t += 0.1, p + Vec2(0.45, 0.0), 0.0, false), out);
  }
  f.finish();
  EXPECT_EQ(out.size(), 70U);
  EXPECT_EQ(f.stats().strides, 7U);
  EXPECT_GE(f.stats().reinits, 1U);           // x = 7 m is a wall: every particle dies there
  EXPECT_NEAR(out.front().p.x(), 5.0, 0.05);  // the start cloud's mean
  for (const MapPoint& m : out) EXPECT_TRUE(std::isfinite(m.p.x()) && std::isfinite(m.p.y()));
  EXPECT_EQ(f.smoothedTrack().size(), out.size());
}

ScenarioResult scenario(const char* floor, std::uint64_t seed, double metres) {
  ScenarioConfig c;
  c.floor = floor;
  c.seed = seed;
  c.routeMetres = metres;
  return runScenario(c);
}

/// The walk of issue 14 in small: an office floor, a consumer gyro, no magnetometer.
TEST(MapFilter, HoldsAnOfficeWalkOnThePlan) {
  const ScenarioResult r = scenario("office", 1, 250.0);
  const double oekfP95 = errorPercentile(r.oekf, r.truth, 95);
  const double fwdP95 = errorPercentile(r.forward, r.truth, 95);
  const double smoothP95 = errorPercentile(r.smoothed, r.truth, 95);
  std::printf(
      "office 250 m: OEKF p95 %.2f m, map live p95 %.2f m, smoothed p95 %.2f m, "
      "%zu strides, %zu resamplings, %zu re-initialisations\n",
      oekfP95, fwdP95, smoothP95, r.stats.strides, r.stats.resamplings, r.stats.reinits);
  EXPECT_EQ(r.smoothed.size(), r.oekf.size());
  EXPECT_LE(smoothP95, 0.75);
  EXPECT_LE(fwdP95, 1.0);
  EXPECT_EQ(wallCrossings(r.smoothed, *r.walls), 0U);
  EXPECT_EQ(r.stats.reinits, 0U);
}

TEST(MapFilter, InAnOpenHallNoWorseThanTheOekf) {
  const ScenarioResult r = scenario("hall", 2, 250.0);
  const auto src = eval::errorsAgainstTruth(r.ins, r.truth);
  const auto oekf = eval::errorsAgainstTruth(r.oekf, r.truth);
  const auto sm = eval::errorsAgainstTruth(r.smoothed, r.truth);
  std::printf("hall 250 m: INS rmse %.2f m, OEKF rmse %.2f m, map smoothed rmse %.2f m\n",
              src.rmse2d, oekf.rmse2d, sm.rmse2d);
  EXPECT_LE(sm.rmse2d, oekf.rmse2d);
  EXPECT_EQ(wallCrossings(r.smoothed, *r.walls), 0U);
}

TEST(MapFilter, FixedSeedGivesIdenticalTracks) {
  ScenarioConfig c;
  c.routeMetres = 60.0;
  c.seed = 4;
  const ScenarioResult a = runScenario(c);
  const ScenarioResult b = runScenario(c);
  ASSERT_EQ(a.smoothed.size(), b.smoothed.size());
  for (std::size_t i = 0; i < a.smoothed.size(); ++i) {
    ASSERT_EQ(a.smoothed[i].p, b.smoothed[i].p);
    ASSERT_EQ(a.forward[i].p, b.forward[i].p);
  }
  c.map.seed = 99;
  const ScenarioResult other = runScenario(c);
  bool differs = false;
  for (std::size_t i = 0; i < a.forward.size() && !differs; ++i) {
    differs = a.forward[i].p != other.forward[i].p;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace footnav::map
