#include "nav/map/scenario.hpp"

#include "nav/attitude/rotation.hpp"
#include "nav/config.hpp"
#include "nav/pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace footnav::map {

sim::NoiseModel consumerNoise() {
  sim::NoiseModel n = sim::NoiseModel::paper();
  n.gyrTurnOnBias = 0.3 * kDegToRad;
  n.gyrRandomWalk = 1e-4;
  return n;
}

sim::SimConfig floorWalk(const SimFloor& floor, std::uint64_t seed, double rateHz) {
  sim::SimConfig c;
  c.route = floor.kind;
  c.waypoints = floor.route;
  c.rateHz = rateHz;
  c.seed = seed;
  c.noise = consumerNoise();
  c.magnetometer = false;
  c.fullTruth = false;
  return c;
}

ScenarioResult runScenario(const ScenarioConfig& cfg) {
  ScenarioResult r;
  r.floor = makeFloor(cfg.floor, cfg.seed, cfg.routeMetres);
  const PlanImage img = rasterize(r.floor);
  r.walls = std::make_shared<WallGrid>(
      WallGrid::fromGrey(img.width, img.height, img.grey, 128, img.frame));
  sim::SimConfig sc = floorWalk(r.floor, cfg.seed, cfg.rateHz);
  if (!cfg.consumerDrift) sc.noise = sim::NoiseModel::paper();
  sim::SimResult s = sim::simulate(sc);
  r.truth = std::move(s.truth);
  StartPose start;
  start.position = r.truth.front().p;
  start.headingDeg = r.truth.front().yawDeg;
  Pipeline pipeline(PipelineConfig{}, start, s.log.rateHz);
  MapStart ms;
  ms.position = Vec2(r.floor.route.front().x, r.floor.route.front().y);
  ms.yawDeg = r.truth.front().yawDeg;
  MapFilter filter(r.walls, cfg.map, ms);
  std::vector<NavEpoch> epochs;
  std::vector<MapPoint> points;
  const std::span<const ImuSample> all(s.log.samples);
  constexpr std::size_t kBlock = 2048;
  auto consume = [&] {
    filter.push(epochs, points);
    for (const NavEpoch& e : epochs) {
      r.ins.push_back({e.t, e.est[static_cast<std::size_t>(EstimatorId::Ins)].p});
      r.oekf.push_back({e.t, e.est[static_cast<std::size_t>(EstimatorId::Oekf)].p});
    }
    epochs.clear();
  };
  for (std::size_t i = 0; i < all.size(); i += kBlock) {
    pipeline.push(all.subspan(i, std::min(kBlock, all.size() - i)), epochs);
    consume();
  }
  pipeline.finish(epochs);
  consume();
  filter.finish();
  for (const MapPoint& m : points) r.forward.push_back({m.t, Vec3(m.p.x(), m.p.y(), m.z)});
  for (const MapPoint& m : filter.smoothedTrack()) {
    r.smoothed.push_back({m.t, Vec3(m.p.x(), m.p.y(), m.z)});
  }
  r.stats = filter.stats();
  r.walkSeconds = s.log.samples.empty() ? 0.0 : s.log.samples.back().t;
  return r;
}

double errorPercentile(const std::vector<eval::TrackPoint>& track,
                       const std::vector<TruthPoint>& truth, double p) {
  std::vector<double> e;
  e.reserve(track.size());
  std::size_t hint = 0;
  for (const auto& q : track) {
    if (truth.empty() || q.t < truth.front().t || q.t > truth.back().t) continue;
    const Vec3 t = eval::interpolate(truth, q.t, hint);
    e.push_back(std::hypot(q.p.x() - t.x(), q.p.y() - t.y()));
  }
  if (e.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::clamp(p / 100.0 * static_cast<double>(e.size() - 1),
                                                     0.0, static_cast<double>(e.size() - 1)));
  std::nth_element(e.begin(), e.begin() + static_cast<std::ptrdiff_t>(k), e.end());
  return e[k];
}

std::size_t wallCrossings(const std::vector<eval::TrackPoint>& track, const WallGrid& walls) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (walls.crosses(track[i - 1].p.head<2>(), track[i].p.head<2>())) ++n;
  }
  return n;
}

}  // namespace footnav::map
