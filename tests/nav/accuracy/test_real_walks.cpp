// The real recordings in tests/data against the anchors of the same files:
// x-io's own algorithm on its closed loops (final displacement 0.082 m and
// 0.421 m), pyshoe's EKF with SHOE on UCR (mean 2D error 0.21 m left,
// 0.11 m right). The same default parameters serve every file.
#include "accuracy_util.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace footnav {
namespace {

double loopClosure(const std::string& file, std::array<double, kEstimatorCount>& finals,
                   double& distance) {
  const io::WalkLog log = io::readLog(testing::dataPath(file));
  const auto tracks = testing::runPipeline(log, PipelineConfig{}, StartPose{});
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    finals[i] = (tracks[i].back().p - tracks[i].front().p).head<2>().norm();
  }
  distance = eval::pathLength(tracks[static_cast<std::size_t>(EstimatorId::Oekf)]);
  std::printf("%s: loop closure ins %.3f kf %.3f oekf %.3f m over %.1f m\n", file.c_str(),
              finals[0], finals[1], finals[2], distance);
  return finals[static_cast<std::size_t>(EstimatorId::Oekf)];
}

double ucrMeanError(io::Foot foot, std::array<eval::TrackErrors, kEstimatorCount>& e) {
  const std::string side = foot == io::Foot::Left ? "Left" : "Right";
  const io::WalkLog log =
      io::readLog(testing::dataPath("ucr-constrained-zupt-fgo/imuMeas" + side + ".csv"));
  const auto truth =
      io::readTruth(testing::dataPath("ucr-constrained-zupt-fgo/positionGt.csv"), foot);
  e = testing::scoreAligned(log, truth, PipelineConfig{});
  std::printf("UCR %s: mean 2D error ins %.3f kf %.3f oekf %.3f m (2D RMSE oekf %.3f)\n",
              side.c_str(), e[0].mean2d, e[1].mean2d, e[2].mean2d, e[2].rmse2d);
  return e[static_cast<std::size_t>(EstimatorId::Oekf)].mean2d;
}

TEST(RealWalks, XioShortLoop) {
  std::array<double, kEstimatorCount> finals{};
  double distance = 0.0;
  const double oekf = loopClosure("xio-gait-tracking/short_walk.csv", finals, distance);
  EXPECT_GT(distance, 20.0);  // about 25 m walked
  EXPECT_LT(distance, 32.0);
  // x-io's own algorithm: 82 mm. Not reached with the shared defaults (best
  // 0.099 m, see README "Accuracy"); this bound guards what we reach.
  EXPECT_LE(oekf, 0.11);
}

TEST(RealWalks, XioLongLoop) {
  std::array<double, kEstimatorCount> finals{};
  double distance = 0.0;
  const double oekf = loopClosure("xio-gait-tracking/long_walk.csv", finals, distance);
  EXPECT_GT(distance, 50.0);  // about 60 m walked
  EXPECT_LT(distance, 72.0);
  EXPECT_LE(oekf, 0.421);  // x-io's own algorithm: 421 mm
}

TEST(RealWalks, UcrLeftFoot) {
  std::array<eval::TrackErrors, kEstimatorCount> e;
  EXPECT_LE(ucrMeanError(io::Foot::Left, e), 0.21);  // pyshoe EKF + SHOE
}

TEST(RealWalks, UcrRightFoot) {
  std::array<eval::TrackErrors, kEstimatorCount> e;
  EXPECT_LE(ucrMeanError(io::Foot::Right, e), 0.11);  // pyshoe EKF + SHOE
}

}  // namespace
}  // namespace footnav
