// Helpers for the accuracy tests: run the pipeline over a log and score each
// estimator the way footnav-cli process does.
#pragma once

#include "nav/attitude/rotation.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/pipeline.hpp"
#include "nav/sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace footnav::testing {

using Tracks = std::array<std::vector<eval::TrackPoint>, kEstimatorCount>;

inline Tracks runPipeline(const io::WalkLog& log, const PipelineConfig& cfg, const StartPose& start,
                          std::size_t* stanceSamples = nullptr) {
  Tracks tracks;
  Pipeline p(cfg, start, log.rateHz);
  std::vector<NavEpoch> out;
  std::size_t stance = 0;
  auto take = [&] {
    for (const NavEpoch& e : out) {
      for (std::size_t i = 0; i < kEstimatorCount; ++i) tracks[i].push_back({e.t, e.est[i].p});
      stance += e.detector.stance ? 1 : 0;
    }
    out.clear();
  };
  for (const ImuSample& s : log.samples) {
    p.push(s, out);
    take();
  }
  p.finish(out);
  take();
  if (stanceSamples != nullptr) *stanceSamples = stance;
  return tracks;
}

/// Runs a simulated walk from its truth's start, heading from the magnetometer.
inline std::array<eval::TrackErrors, kEstimatorCount> scoreSim(const sim::SimResult& r,
                                                               const PipelineConfig& cfg) {
  StartPose start;
  start.position = r.truth.front().p;
  if (!r.log.hasMag) start.headingDeg = r.truth.front().yawDeg;
  const Tracks t = runPipeline(r.log, cfg, start);
  std::array<eval::TrackErrors, kEstimatorCount> e;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) e[i] = eval::errorsAgainstTruth(t[i], r.truth);
  return e;
}

/// Truth with no heading: align each track's first metre on the truth's
/// (cli.md "heading@1m").
inline std::array<eval::TrackErrors, kEstimatorCount> scoreAligned(
    const io::WalkLog& log, const std::vector<TruthPoint>& truth, const PipelineConfig& cfg) {
  StartPose start;
  start.position = truth.front().p;
  Tracks t = runPipeline(log, cfg, start);
  std::array<eval::TrackErrors, kEstimatorCount> e;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    eval::rotateTrack(t[i], t[i].front().p, eval::headingAlignment(t[i], truth));
    e[i] = eval::errorsAgainstTruth(t[i], truth);
  }
  return e;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

inline std::string dataPath(const std::string& rel) {
  return std::string(FOOTNAV_TEST_DATA) + "/" + rel;
}

}  // namespace footnav::testing
