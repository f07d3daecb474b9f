// The error-state covariance algebra (nav/filters/error_state) against the
// dense textbook formulas it replaces: Phi P Phi^T + Q with Phi = I + F dt
// (algorithms.md 2.2) and the Joseph form with a weighted gain (2.5, 6.4).
#include "nav/attitude/rotation.hpp"
#include "nav/filters/error_state.hpp"

#include <gtest/gtest.h>

namespace footnav {
namespace {

TEST(ErrorState, PredictEqualsDensePhiPPhiT) {
  ErrorStateCore core;
  EstimatorState x;
  x.q = quatExp(Vec3(0.3, -0.2, 1.1));
  x.v = Vec3(0.4, -0.1, 0.05);
  x.ba = Vec3(0.01, -0.02, 0.03);
  x.bg = Vec3(0.001, 0.002, -0.001);
  InitialUncertainty p0;
  core.reset(x, p0);
  ProcessNoise q;
  ImuSample s;
  s.acc = Vec3(1.5, -0.7, 9.3);
  s.gyr = Vec3(0.8, -1.9, 0.4);
  const double dt = 0.01;
  // P away from diagonal after some steps and updates; then one step is compared.
  constexpr std::array<int, 3> kVel{kIdxV, kIdxV + 1, kIdxV + 2};
  for (int k = 0; k < 30; ++k) {
    core.predict(s, dt, q, kStandardGravity);
    if (k % 3 == 0)
      core.update<3>(Vec3(0.01, -0.02, 0.005), kVel, Mat3::Identity() * 1e-4, Vec3::Ones());
  }
  const Mat15 before = core.covariance();
  core.predict(s, dt, q, kStandardGravity);
  const MechanizationStep& m = core.lastStep();
  Mat15 f = Mat15::Zero();
  f.block<3, 3>(kIdxP, kIdxV) = Mat3::Identity();
  f.block<3, 3>(kIdxV, kIdxTheta) = -skew(m.fn);
  f.block<3, 3>(kIdxV, kIdxBa) = -m.cMid;
  f.block<3, 3>(kIdxTheta, kIdxBg) = -m.cMid;
  const Mat15 phi = Mat15::Identity() + f * dt;
  Mat15 expected = phi * before * phi.transpose();
  EXPECT_NEAR((core.propagatedVelocity() - expected.block<3, 3>(kIdxV, kIdxV)).norm(), 0.0, 1e-15);
  expected.diagonal() += core.processNoise();
  EXPECT_LT((core.covariance() - expected).cwiseAbs().maxCoeff(),
            1e-13 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(core.covariance(), core.covariance().transpose());  // exactly symmetric
}

TEST(ErrorState, UpdateEqualsDenseJosephWithWeightedGain) {
  ErrorStateCore core;
  EstimatorState x;
  InitialUncertainty p0;
  p0.position = 0.3;
  p0.velocity = 0.2;
  core.reset(x, p0);
  ProcessNoise q;
  ImuSample s;
  s.acc = Vec3(0.4, 0.9, 9.9);
  s.gyr = Vec3(-0.5, 1.2, 0.3);
  for (int k = 0; k < 40; ++k) core.predict(s, 0.01, q, kStandardGravity);  // fill P
  const Mat15 p = core.covariance();
  constexpr std::array<int, 3> kVel{kIdxV, kIdxV + 1, kIdxV + 2};
  const Vec3 z(0.03, -0.01, 0.02);
  Mat3 r = Mat3::Identity() * 2e-4;
  r(0, 1) = r(1, 0) = 3e-5;
  const Vec3 w(0.4, 1.0, 0.7);  // the activation weights of 6.4
  const Vec15 dx = core.update<3>(z, kVel, r, w);

  Eigen::Matrix<double, 3, 15> h = Eigen::Matrix<double, 3, 15>::Zero();
  h.block<3, 3>(0, kIdxV) = Mat3::Identity();
  const Mat3 sm = h * p * h.transpose() + r;
  const Eigen::Matrix<double, 15, 3> k = p * h.transpose() * sm.inverse() * w.asDiagonal();
  const Mat15 ikh = Mat15::Identity() - k * h;
  const Mat15 expected = ikh * p * ikh.transpose() + k * r * k.transpose();
  EXPECT_LT((dx - k * z).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((core.covariance() - expected).cwiseAbs().maxCoeff(),
            1e-13 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(core.covariance(), core.covariance().transpose());
}

TEST(ErrorState, SmallAngleExponentialMatchesTheClosedForm) {
  for (double a : {0.0, 1e-9, 1e-5, 1e-3, 0.0199, 0.0201, 0.3}) {
    const Vec3 axis = Vec3(0.36, -0.48, 0.8);  // unit
    const Vec3 theta = a * axis;
    const Quat q = quatExp(theta);
    const Quat ref(Eigen::AngleAxisd(a, axis));
    EXPECT_NEAR(q.angularDistance(ref), 0.0, 1e-15) << a;
    EXPECT_NEAR(q.norm(), 1.0, 1e-15) << a;
  }
}

}  // namespace
}  // namespace footnav
