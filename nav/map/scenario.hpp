// A whole map-matching case in one call (tests, benchmarks, `simulate
// --floor`): a simulated floor plan, the simulator walking its route with a
// consumer-grade gyro and no magnetometer, the pipeline, the map filter, and
// the tracks scored against the truth (no alignment: the walk starts where
// the truth does, in the plan's frame).
#pragma once

#include "nav/eval/metrics.hpp"
#include "nav/map/floor_gen.hpp"
#include "nav/map/map_filter.hpp"
#include "nav/sim/simulator.hpp"

#include <memory>
#include <string>
#include <vector>

namespace footnav::map {

/// The drift of issue 14: a consumer MEMS gyro (turn-on bias 0.3 deg/s per
/// axis, bias random walk 1e-4 rad/s/sqrt(s)) on the paper's other errors.
[[nodiscard]] sim::NoiseModel consumerNoise();

/// The simulator's configuration for walking `floor`'s route.
[[nodiscard]] sim::SimConfig floorWalk(const SimFloor& floor, std::uint64_t seed,
                                       double rateHz = 100.0);

struct ScenarioConfig {
  std::string floor = "office";
  std::uint64_t seed = 1;
  double routeMetres = 640.0;
  double rateHz = 100.0;
  bool consumerDrift = true;  ///< consumerNoise(), else the paper's sensor errors
  MapConfig map;
};

struct ScenarioResult {
  SimFloor floor;
  std::shared_ptr<WallGrid> walls;
  std::vector<TruthPoint> truth;
  std::vector<eval::TrackPoint> ins;
  std::vector<eval::TrackPoint> oekf;
  std::vector<eval::TrackPoint> forward;   ///< the map filter's live track
  std::vector<eval::TrackPoint> smoothed;  ///< smoothedTrack()
  MapStats stats;
  double walkSeconds = 0.0;
};

[[nodiscard]] ScenarioResult runScenario(const ScenarioConfig& cfg);

/// The p-th percentile (0..100) of the track's horizontal errors against the truth.
[[nodiscard]] double errorPercentile(const std::vector<eval::TrackPoint>& track,
                                     const std::vector<TruthPoint>& truth, double p);
/// How many consecutive track points are joined by a segment that touches a wall.
[[nodiscard]] std::size_t wallCrossings(const std::vector<eval::TrackPoint>& track,
                                        const WallGrid& walls);

}  // namespace footnav::map
