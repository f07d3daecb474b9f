// The real-walk table: every recording in tests/data through nav::Pipeline
// with one parameter set, scored the way each source says (README "Accuracy"):
//   x-io, OpenShoe 250 Hz and 820 Hz: 2D loop closure |p_end - p_start|, m and
//     % of the OEKF's path (the walkers came back to the start);
//   UCR: mean 2D error against motion capture after heading@1m;
//   gaitmap: mean 2D error against the motion-capture heel after the best
//     rigid 2D fit;
//   gaitmap stairs: height change (no truth; ascent > 0, descent < 0).
// Usage: footnav_realwalks [--config FILE] [--data DIR]
// Prints one row per walk and estimator, and the longest stance gap.
#include "nav/config_json.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/pipeline.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

namespace {
using namespace footnav;

struct Run {
  std::array<std::vector<eval::TrackPoint>, kEstimatorCount> tracks;
  double longestNoStance = 0.0;  ///< s, longest stretch without stance after the first
  std::size_t stances = 0;
  std::size_t gaps = 0;
};

Run run(const io::WalkLog& log, const PipelineConfig& cfg, const StartPose& start) {
  Run r;
  Pipeline p(cfg, start, log.rateHz);
  std::vector<NavEpoch> out;
  p.push(std::span<const ImuSample>(log.samples), out);
  p.finish(out);
  double lastStance = -1.0;
  bool prev = false;
  for (const NavEpoch& e : out) {
    for (std::size_t i = 0; i < kEstimatorCount; ++i) r.tracks[i].push_back({e.t, e.est[i].p});
    if (e.detector.stance) {
      if (lastStance >= 0.0) r.longestNoStance = std::max(r.longestNoStance, e.t - lastStance);
      lastStance = e.t;
      if (!prev) ++r.stances;
    }
    prev = e.detector.stance;
  }
  return r;
}

void closure(const std::string& name, const io::WalkLog& log, const PipelineConfig& cfg) {
  const Run r = run(log, cfg, StartPose{});
  std::printf("%-34s", name.c_str());
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    const auto& t = r.tracks[i];
    const double c = (t.back().p - t.front().p).head<2>().norm();
    const double d = eval::pathLength(t);
    std::printf("  %s %6.3f m %5.2f %%", estimatorName(static_cast<EstimatorId>(i)), c,
                d > 0 ? 100.0 * c / d : 0.0);
  }
  std::printf("  path %.1f m, %zu stances, longest no-stance %.2f s\n",
              eval::pathLength(r.tracks[2]), r.stances, r.longestNoStance);
}

void mocap(const std::string& name, const io::WalkLog& log, const std::vector<TruthPoint>& truth,
           const PipelineConfig& cfg, bool rigid) {
  StartPose start;
  start.position = truth.front().p;
  Run r = run(log, cfg, start);
  std::printf("%-34s", name.c_str());
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    auto& t = r.tracks[i];
    if (rigid) {
      eval::applyRigid(t, eval::rigidAlignment(t, truth));
    } else {
      eval::rotateTrack(t, t.front().p, eval::headingAlignment(t, truth));
    }
    const eval::TrackErrors e = eval::errorsAgainstTruth(t, truth);
    std::printf("  %s mean %6.3f max %6.3f", estimatorName(static_cast<EstimatorId>(i)), e.mean2d,
                e.max2d);
  }
  std::printf("  path %.1f m, %zu stances, longest no-stance %.2f s\n",
              eval::pathLength(r.tracks[2]), r.stances, r.longestNoStance);
}

void height(const std::string& name, const io::WalkLog& log, const PipelineConfig& cfg) {
  const Run r = run(log, cfg, StartPose{});
  std::printf("%-34s", name.c_str());
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    const auto& t = r.tracks[i];
    std::printf("  %s dz %+6.2f m", estimatorName(static_cast<EstimatorId>(i)),
                t.back().p.z() - t.front().p.z());
  }
  std::printf("  path %.1f m, %zu stances, longest no-stance %.2f s\n",
              eval::pathLength(r.tracks[2]), r.stances, r.longestNoStance);
}

}  // namespace

int main(int argc, char** argv) {
  std::string data = FOOTNAV_TEST_DATA;
  PipelineConfig cfg;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--config") == 0 && i + 1 < argc) {
        cfg = loadConfigFile(argv[++i]);
      } else if (std::strcmp(argv[i], "--data") == 0 && i + 1 < argc) {
        data = argv[++i];
      } else {
        std::fprintf(stderr, "usage: footnav_realwalks [--config FILE] [--data DIR]\n");
        return 2;
      }
    }
    const auto path = [&](const std::string& rel) { return data + "/" + rel; };
    closure("xio short", io::readLog(path("xio-gait-tracking/short_walk.csv")), cfg);
    closure("xio long", io::readLog(path("xio-gait-tracking/long_walk.csv")), cfg);
    for (const char* m : {"2", "31", "36", "44"}) {
      closure(std::string("openshoe250 _") + m,
              io::readLog(path(std::string("openshoe-microstrain-250hz/Measurement_100521_") + m +
                               "/data_inert.txt")),
              cfg);
    }
    io::ReadOptions raw;
    raw.rateHz = 820.0;
    closure("openshoe820", io::readLog(path("openshoe-c-adis-820hz/OpenShoeDataSet.txt"), raw),
            cfg);
    for (const io::Foot foot : {io::Foot::Left, io::Foot::Right}) {
      const std::string side = foot == io::Foot::Left ? "Left" : "Right";
      mocap("ucr " + side, io::readLog(path("ucr-constrained-zupt-fgo/imuMeas" + side + ".csv")),
            io::readTruth(path("ucr-constrained-zupt-fgo/positionGt.csv"), foot), cfg, false);
      io::ReadOptions o;
      o.foot = foot;
      mocap("gaitmap " + side, io::readLog(path("madlab-gaitmap-example/imu_sample.csv"), o),
            io::readTruth(path("madlab-gaitmap-example/mocap_sample.csv"), foot), cfg, true);
      height("gaitmap stairs up " + side,
             io::readLog(path("madlab-gaitmap-example/imu_sample_healthy_stair_up.csv"), o), cfg);
      height("gaitmap stairs down " + side,
             io::readLog(path("madlab-gaitmap-example/imu_sample_healthy_stair_down.csv"), o), cfg);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footnav_realwalks: %s\n", e.what());
    return 3;
  }
  return 0;
}
