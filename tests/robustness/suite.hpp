// The robustness suite (docs/robustness.md): a Monte Carlo over gait x IMU
// grade x rate x faults of simulated walks, each run through nav::Pipeline
// with one parameter set and scored against its truth, summarised per class.
// Deterministic: a walk is a function of its seed alone; even seeds are the
// "tune" half, odd seeds the "report" half.
#pragma once

#include "nav/config.hpp"
#include "nav/pipeline.hpp"
#include "nav/sim/simulator.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace footnav::robustness {

/// The factors and their levels, in report order.
struct Factor {
  std::string name;  ///< "gait", "imu", "rate", "fault"
  std::vector<std::string> levels;
};
[[nodiscard]] const std::vector<Factor>& factors();

struct WalkSpec {
  int seed = 1;
  std::string gait;   ///< slow, normal, fast, run, stairs, turns
  std::string imu;    ///< paper, industrial, consumer, each also "-nomag"
  std::string rate;   ///< "60" ... "1000"
  std::string fault;  ///< none, spikes, slips, skids, saturation, jitter, gaps, mixed
  sim::SimConfig sim;
  [[nodiscard]] const std::string& level(const std::string& factor) const;
  [[nodiscard]] bool tuneHalf() const { return seed % 2 == 0; }
};

/// The walk of one seed and one class (throws std::invalid_argument on an
/// unknown level).
[[nodiscard]] WalkSpec makeWalk(int seed, const std::string& gait, const std::string& imu,
                                const std::string& rate, const std::string& fault);

/// Seeds 1..walks, each factor's levels balanced within each half.
[[nodiscard]] std::vector<WalkSpec> design(int walks);

struct WalkResult {
  int seed = 0;
  std::string gait, imu, rate, fault;
  double seconds = 0.0;     ///< walk duration
  double distance = 0.0;    ///< truth's horizontal path, m
  std::size_t samples = 0;  ///< rows given to the pipeline
  std::size_t nanRows = 0;  ///< rows dropped before it (non-finite values, as --skip-bad-rows)
  /// per estimator (INS, KF, OEKF); +inf when the track is not finite
  std::array<double, kEstimatorCount> rmse{};
  std::array<double, kEstimatorCount> finalPct{};   ///< final error, % of distance
  std::array<double, kEstimatorCount> distRatio{};  ///< track path / truth path
  double stanceShare = 0.0;                         ///< samples the detector called stance / all
  double trueFlatShare = 0.0;                       ///< samples the foot was truly flat / all
  double longestNoStance = 0.0;  ///< s, longest run without detected stance while walking
  [[nodiscard]] const std::string& level(const std::string& factor) const;
};

[[nodiscard]] WalkResult runWalk(const WalkSpec& spec, const PipelineConfig& cfg);

/// Runs every walk on `threads` threads; results in the order of `walks`.
[[nodiscard]] std::vector<WalkResult> runAll(const std::vector<WalkSpec>& walks,
                                             const PipelineConfig& cfg, int threads);

struct Stat {
  double median = 0.0;
  double p95 = 0.0;
  double worst = 0.0;
};
[[nodiscard]] Stat statOf(std::vector<double> v);

/// Markdown tables: all walks, then one table per factor; then the worst walks.
[[nodiscard]] std::string markdown(const std::vector<WalkResult>& results,
                                   const std::string& title);
[[nodiscard]] std::string csv(const std::vector<WalkResult>& results);
[[nodiscard]] std::string json(const std::vector<WalkResult>& results, const std::string& title);

}  // namespace footnav::robustness
