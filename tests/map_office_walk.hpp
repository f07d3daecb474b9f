// A simulated office walk through the pipeline (issue 14), shared by the map
// stage's test and benchmark: the floor, its walls as the CLI reads them, the
// truth's start and the pipeline's epochs.
#pragma once

#include "app/plan_walls.hpp"
#include "nav/map/scenario.hpp"

#include <memory>
#include <span>
#include <vector>

namespace footnav::testing {

struct OfficeWalk {
  std::shared_ptr<map::WallGrid> walls;
  map::MapStart start;
  std::vector<NavEpoch> epochs;
};

inline OfficeWalk officeWalk(std::uint64_t seed, double routeMetres) {
  const map::SimFloor floor = map::makeFloor("office", seed, routeMetres);
  const map::PlanImage img = map::rasterize(floor);
  OfficeWalk w;
  w.walls = app::wallsFromImage(app::planImage(img), img.frame, app::kDefaultWallThreshold);
  const sim::SimResult s = sim::simulate(map::floorWalk(floor, seed, 100.0));
  StartPose start;
  start.position = s.truth.front().p;
  start.headingDeg = s.truth.front().yawDeg;
  w.start = map::MapStart{s.truth.front().p.head<2>(), s.truth.front().yawDeg};
  Pipeline pipeline(PipelineConfig{}, start, s.log.rateHz);
  pipeline.push(std::span<const ImuSample>(s.log.samples), w.epochs);
  pipeline.finish(w.epochs);
  return w;
}

}  // namespace footnav::testing
