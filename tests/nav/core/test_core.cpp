// Hand-checkable cases for each stage of the navigation core.
#include "nav/attitude/alignment.hpp"
#include "nav/attitude/fusion.hpp"
#include "nav/attitude/rotation.hpp"
#include "nav/config_json.hpp"
#include "nav/filters/estimators.hpp"
#include "nav/ins/strapdown.hpp"
#include "nav/pipeline.hpp"
#include "nav/zupt/detector.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <random>
#include <span>

namespace footnav {
namespace {

constexpr double kG = kStandardGravity;

ImuSample stillSample(double t, const Quat& q, const Vec3& gyroBias = Vec3::Zero()) {
  ImuSample s;
  s.t = t;
  s.acc = q.conjugate() * Vec3(0, 0, kG);
  s.gyr = gyroBias;
  return s;
}

std::vector<NavEpoch> runAll(Pipeline& p, const std::vector<ImuSample>& samples) {
  std::vector<NavEpoch> out;
  for (const auto& s : samples) p.push(s, out);
  p.finish(out);
  return out;
}

TEST(Rotation, PureRotationIntegratesToTheRightQuaternion) {
  const Vec3 w(0.3, -0.2, 1.1);  // rad/s, constant
  Quat q = Quat::Identity();
  for (int i = 0; i < 1000; ++i) propagateAttitude(q, w, 0.001, nullptr);
  const Quat expected = quatExp(w * 1.0);
  EXPECT_LT(q.angularDistance(expected), 1e-12);
  // And matches Eigen's angle-axis for the same rotation vector.
  const Quat aa(Eigen::AngleAxisd(w.norm(), w.normalized()));
  EXPECT_LT(q.angularDistance(aa), 1e-12);
}

TEST(Rotation, RollPitchYawRoundTrip) {
  const Quat q = fromRollPitchYaw(0.1, -0.4, 2.5);
  const Vec3 rpy = rollPitchYaw(q);
  EXPECT_NEAR(rpy.x(), 0.1, 1e-12);
  EXPECT_NEAR(rpy.y(), -0.4, 1e-12);
  EXPECT_NEAR(rpy.z(), 2.5, 1e-12);
}

TEST(Strapdown, ConstantAccelerationIsIntegratedExactly) {
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  Quat q = Quat::Identity();
  const Vec3 f(1.0, 0.0, kG);  // 1 m/s^2 east, gravity cancelled
  for (int i = 0; i < 100; ++i) mechanize(p, v, q, f, Vec3::Zero(), 0.01, kG);
  EXPECT_NEAR(v.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.x(), 0.5, 1e-12);  // trapezoid is exact for constant a
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
}

TEST(Alignment, TiltHeadingAndGyroBiasFromStillSamples) {
  const Quat truth = fromRollPitchYaw(0.05, -0.08, 0.7);
  const Vec3 bias(0.01, -0.02, 0.003);
  const Vec3 magN(0.0, 20.0, -40.0);  // ENU, north along +y, dip down
  std::vector<ImuSample> still;
  for (int i = 0; i < 100; ++i) {
    ImuSample s = stillSample(i * 0.01, truth, bias);
    s.mag = truth.conjugate() * magN;
    still.push_back(s);
  }
  const Alignment a = alignStill(still, AlignmentConfig{}, std::nullopt);
  EXPECT_TRUE(a.done);
  EXPECT_EQ(a.headingSource, "magnetometer");
  EXPECT_LT(a.q.angularDistance(truth), 1e-9);
  EXPECT_NEAR(a.headingDeg, 0.7 * kRadToDeg, 1e-7);
  EXPECT_LT((a.gyroBias - bias).norm(), 1e-12);
  EXPECT_NEAR(a.magDipDeg, std::atan2(40.0, 20.0) * kRadToDeg, 1e-9);
  const Alignment given = alignStill(still, AlignmentConfig{}, 90.0);
  EXPECT_NEAR(given.headingDeg, 90.0, 1e-9);
  EXPECT_EQ(given.headingSource, "given");
}

TEST(Fusion, ConvergesFromAWrongTiltAndEstimatesTheGyroBias) {
  FusionConfig cfg;
  cfg.stanceOnly = false;
  cfg.ki = 0.05;
  AttitudeFusion f(cfg, kG);
  const Quat truth = fromRollPitchYaw(0.0, 0.0, 0.0);
  f.reset(fromRollPitchYaw(0.3, -0.4, 0.0), Vec3::Zero(), 0.0, 0.0, 0.0);
  const Vec3 bias(0.01, -0.008, 0.0);
  for (int i = 0; i < 60 * 100; ++i) f.update(stillSample(i * 0.01, truth, bias), 0.01, true);
  const Vec3 rpy = rollPitchYaw(f.attitude());
  EXPECT_LT(std::abs(rpy.x()), 0.2 * kDegToRad);
  EXPECT_LT(std::abs(rpy.y()), 0.2 * kDegToRad);
  EXPECT_NEAR(f.integral().x(), -bias.x(), 0.1 * std::abs(bias.x()));
  EXPECT_NEAR(f.integral().y(), -bias.y(), 0.1 * std::abs(bias.y()));
}

TEST(Detector, StillIsStanceAndShakingIsNot) {
  DetectorConfig cfg;
  ZuptDetector d(cfg, kG, 100.0);
  std::vector<DetectorStats> out;
  for (int i = 0; i < 300; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    if (i >= 100 && i < 200) {  // a swing: large rate and acceleration
      s.gyr = Vec3(0.0, 4.0 * std::sin(i * 0.3), 0.0);
      s.acc += Vec3(8.0 * std::sin(i * 0.5), 0.0, 5.0 * std::cos(i * 0.4));
    }
    d.push(s);
    DetectorStats st;
    while (d.pop(st)) out.push_back(st);
  }
  d.finish();
  DetectorStats st;
  while (d.pop(st)) out.push_back(st);
  ASSERT_EQ(out.size(), 300u);
  for (int i = 0; i < 90; ++i) EXPECT_TRUE(out[i].stance) << i;
  for (int i = 110; i < 190; ++i) EXPECT_FALSE(out[i].stance) << i;
  for (int i = 215; i < 300; ++i) EXPECT_TRUE(out[i].stance) << i;
  EXPECT_GT(out[150].accVar, cfg.accVarMax);
  EXPECT_NEAR(out[10].accNorm, kG, 1e-5);
}

TEST(Detector, DropsStanceRunsShorterThanTheMinimum) {
  DetectorConfig cfg;
  cfg.type = DetectorType::Shoe;
  cfg.medianWindow = 0.0;  // no median filter: isolate the minimum-length rule
  cfg.minStance = 0.05;    // 5 samples
  ZuptDetector d(cfg, kG, 100.0);
  std::vector<DetectorStats> out;
  for (int i = 0; i < 60; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    const bool still = (i >= 20 && i < 23) || (i >= 40 && i < 50);  // 3 and 10 samples
    if (!still) s.gyr = Vec3(0.0, 3.0, 0.0);
    d.push(s);
  }
  d.finish();
  DetectorStats st;
  while (d.pop(st)) out.push_back(st);
  ASSERT_EQ(out.size(), 60u);
  for (int i = 19; i < 25; ++i) EXPECT_FALSE(out[i].stance) << i;
  for (int i = 42; i < 48; ++i) EXPECT_TRUE(out[i].stance) << i;
}

TEST(Pipeline, AStillImuStaysPut) {
  PipelineConfig cfg;
  Pipeline p(cfg, StartPose{Vec3(1.0, 2.0, 0.0), std::nullopt}, 100.0);
  const Quat tilt = fromRollPitchYaw(0.02, -0.03, 0.0);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<ImuSample> samples;
  for (int i = 0; i < 6000; ++i) {  // 60 s
    ImuSample s = stillSample(i * 0.01, tilt, Vec3(0.002, -0.001, 0.0005));
    s.acc += 0.005 * Vec3(n(rng), n(rng), n(rng));
    s.gyr += 0.001 * Vec3(n(rng), n(rng), n(rng));
    samples.push_back(s);
  }
  const auto epochs = runAll(p, samples);
  ASSERT_EQ(epochs.size(), samples.size());
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    const Vec3 d = epochs.back().est[i].p - Vec3(1.0, 2.0, 0.0);
    EXPECT_LT(d.norm(), 0.005) << estimatorName(static_cast<EstimatorId>(i));
  }
  EXPECT_TRUE(epochs.back().detector.stance);
  EXPECT_TRUE(p.alignment().done);
}

/// 3 s still, then 0.5 s bursts of rotation and acceleration every second.
std::vector<ImuSample> stillThenMoving(int n) {
  std::vector<ImuSample> samples;
  for (int i = 0; i < n; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    if (i > 300 && (i / 50) % 2 == 0) {
      s.gyr = Vec3(0.0, 2.0 * std::sin(i * 0.2), 0.1);
      s.acc += Vec3(3.0 * std::sin(i * 0.1), 0.0, 1.0);
    }
    samples.push_back(s);
  }
  return samples;
}

TEST(Pipeline, IsDeterministic) {
  PipelineConfig cfg;
  const std::vector<ImuSample> samples = stillThenMoving(2000);
  Pipeline a(cfg, StartPose{}, 100.0);
  Pipeline b(cfg, StartPose{}, 100.0);
  const auto ea = runAll(a, samples);
  const auto eb = runAll(b, samples);
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t k = 0; k < ea.size(); ++k) {
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      ASSERT_EQ(ea[k].est[i].p, eb[k].est[i].p);
      ASSERT_EQ(ea[k].est[i].q.coeffs(), eb[k].est[i].q.coeffs());
    }
  }
}

// A block push (the KF on a second thread, or not) gives the epochs of the
// same samples pushed one by one, bit for bit, blocks of any length.
TEST(Pipeline, BlockPushMatchesSamplePush) {
  PipelineConfig cfg;
  const std::vector<ImuSample> samples = stillThenMoving(3000);
  Pipeline one(cfg, StartPose{}, 100.0);
  const auto ref = runAll(one, samples);
  for (const bool parallel : {false, true}) {
    for (const std::size_t block : {std::size_t{7}, std::size_t{300}, std::size_t{1024}}) {
      Pipeline p(cfg, StartPose{}, 100.0);
      p.setParallel(parallel);
      std::vector<NavEpoch> out;
      const std::span<const ImuSample> all(samples);
      for (std::size_t i = 0; i < all.size(); i += block)
        p.push(all.subspan(i, std::min(block, all.size() - i)), out);
      p.finish(out);
      ASSERT_EQ(out.size(), ref.size()) << "block " << block;
      for (std::size_t k = 0; k < ref.size(); ++k) {
        for (std::size_t i = 0; i < kEstimatorCount; ++i) {
          ASSERT_EQ(out[k].est[i].p, ref[k].est[i].p) << "block " << block << " epoch " << k;
          ASSERT_EQ(out[k].est[i].v, ref[k].est[i].v);
          ASSERT_EQ(out[k].est[i].q.coeffs(), ref[k].est[i].q.coeffs());
          ASSERT_EQ(out[k].info[i].innovation, ref[k].info[i].innovation);
          ASSERT_EQ(out[k].info[i].fading, ref[k].info[i].fading);
        }
        ASSERT_EQ(out[k].t, ref[k].t);
      }
    }
  }
}

// OEKF internals ----------------------------------------------------------

struct FilterHarness {
  KfConfig kf;
  OekfConfig oekf;
  MagAidingConfig mag;
  EstimatorInit init;
  FilterHarness() {
    init.alignment.done = true;
    mag.enabled = false;
  }
};

TEST(Oekf, OutlierWeightClipsAnInjectedVelocityOutlier) {
  FilterHarness h;
  KfEstimator kf(h.kf, h.mag, kG);
  OekfEstimator oekf(h.kf, h.oekf, h.mag, kG);
  kf.reset(h.init);
  oekf.reset(h.init);
  StepContext ctx;
  ctx.stance = true;
  for (int i = 0; i < 300; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    if (i == 200) s.acc.x() += 80.0;  // one-sample glitch: 0.8 m/s of false velocity
    ctx.stanceSamples = static_cast<std::size_t>(i);
    kf.step(s, 0.01, ctx);
    oekf.step(s, 0.01, ctx);
    if (i == 200) {
      const UpdateInfo& o = oekf.info();
      EXPECT_TRUE(o.outlier);
      EXPECT_LT(o.weights.x(), 0.2);
      EXPECT_DOUBLE_EQ(o.weights.y(), 1.0);
      // f_i v_i is the innovation clipped to kappa sqrt(S_ii) (6.3), S from R_{k-1}.
      const double sxx =
          oekf.core().propagatedVelocity()(0, 0) + oekf.core().processNoise()(3) + o.rDiag.x();
      EXPECT_NEAR(std::abs(o.weights.x() * o.innovation.x()), 3.0 * std::sqrt(sxx), 1e-9);
      EXPECT_NEAR(o.innovation.x(), -0.8, 0.01);
      EXPECT_FALSE(o.diverged);
      EXPECT_FALSE(kf.info().outlier);
      EXPECT_DOUBLE_EQ(kf.info().weights.x(), 1.0);
    }
  }
}

// The gated ZARU: a still stance teaches the gyro bias; a foot turning in
// stance (above the gate) must not.
TEST(Kf, GatedZaruLearnsTheGyroBiasOnlyWhileStill) {
  FilterHarness h;
  const Vec3 bias(0.004, -0.006, 0.008);  // rad/s, inside the 0.02 rad/s gate
  KfEstimator still(h.kf, h.mag, kG);
  KfEstimator turning(h.kf, h.mag, kG);
  still.reset(h.init);
  turning.reset(h.init);
  StepContext ctx;
  ctx.stance = true;
  for (int i = 0; i < 1500; ++i) {  // 15 s
    ctx.stanceSamples = static_cast<std::size_t>(i);
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    s.gyr = bias;
    still.step(s, 0.01, ctx);
    s.gyr = bias + Vec3(0.0, 0.0, 0.3);  // turning at 17 deg/s
    turning.step(s, 0.01, ctx);
  }
  EXPECT_LT((still.state().bg - bias).norm(), 0.2 * bias.norm());
  EXPECT_LT(turning.state().bg.z(), 0.05);  // not pulled towards 0.3 rad/s
  // With the gate opened it would be: the reason for the gate.
  h.kf.zaruGyroMax = 0.0;
  KfEstimator ungated(h.kf, h.mag, kG);
  ungated.reset(h.init);
  for (int i = 0; i < 1000; ++i) {
    ctx.stanceSamples = static_cast<std::size_t>(i);
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    s.gyr = bias + Vec3(0.0, 0.0, 0.3);
    ungated.step(s, 0.01, ctx);
  }
  EXPECT_GT(ungated.state().bg.z(), 0.1);
}

// A foot that skids 3 cm over 0.2 s (minimum jerk) while the detector says
// stance: the KF pins it, the OEKF's slide test coasts through it.
TEST(Oekf, SlideTestCoastsThroughASkid) {
  FilterHarness h;
  KfEstimator kf(h.kf, h.mag, kG);
  OekfEstimator oekf(h.kf, h.oekf, h.mag, kG);
  kf.reset(h.init);
  oekf.reset(h.init);
  StepContext ctx;
  ctx.stance = true;
  constexpr double kD = 0.03, kT = 0.2, kT0 = 0.3;
  int sliding = 0;
  for (int i = 0; i < 100; ++i) {
    const double t = i * 0.01;
    ImuSample s = stillSample(t, Quat::Identity());
    const double tau = (t - kT0) / kT;
    if (tau > 0.0 && tau < 1.0)
      s.acc.x() += kD / (kT * kT) * (60 * tau - 180 * tau * tau + 120 * tau * tau * tau);
    ctx.stanceSamples = static_cast<std::size_t>(i);
    kf.step(s, 0.01, ctx);
    oekf.step(s, 0.01, ctx);
    sliding += oekf.info().sliding ? 1 : 0;
  }
  EXPECT_GT(sliding, 5);
  EXPECT_LT(sliding, 25);  // and it ends with the slide
  EXPECT_NEAR(oekf.state().p.x(), kD, 0.005);
  EXPECT_LT(kf.state().p.x(), 0.5 * kD);
  EXPECT_LT(oekf.state().v.norm(), 0.01);
}

// A velocity left wrong by the swing (a biased accelerometer) is the state's
// error, not a slide: the OEKF still corrects it at the stance, exactly as
// it would without the slide test.
TEST(Oekf, SlideTestLeavesADriftedVelocityToTheUpdate) {
  FilterHarness h;
  OekfEstimator oekf(h.kf, h.oekf, h.mag, kG);
  h.oekf.slideTest = false;
  OekfEstimator plain(h.kf, h.oekf, h.mag, kG);
  oekf.reset(h.init);
  plain.reset(h.init);
  StepContext ctx;
  int sliding = 0;
  for (int i = 0; i < 150; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    ctx.stance = i >= 50;
    if (!ctx.stance) s.acc.x() += 2.0;  // 1 m/s of false velocity by the stance
    ctx.stanceSamples = ctx.stance ? static_cast<std::size_t>(i - 50) : 0;
    oekf.step(s, 0.01, ctx);
    plain.step(s, 0.01, ctx);
    sliding += oekf.info().sliding ? 1 : 0;
    if (i == 50) {
      EXPECT_TRUE(oekf.info().outlier);  // the first update is clipped
    }
  }
  EXPECT_EQ(sliding, 0);
  EXPECT_EQ(oekf.state().v, plain.state().v);
  EXPECT_EQ(oekf.state().p, plain.state().p);
  EXPECT_LT(oekf.state().v.norm(), 0.05);  // from 1 m/s
}

TEST(Oekf, FadingFactorRisesWhenTheModelIsWrong) {
  FilterHarness h;
  h.kf.noise.accNoise = 1e-4;  // far too confident a model
  h.oekf.sageHusa = false;
  h.oekf.lambda = 7.0;  // inside (3.67, 9), where the clipped innovation can fire it
  OekfEstimator oekf(h.kf, h.oekf, h.mag, kG);
  oekf.reset(h.init);
  StepContext ctx;
  ctx.stance = true;
  double maxMu = 1.0;
  int diverged = 0;
  for (int i = 0; i < 400; ++i) {
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    // From 2 s on the "stance" moves: a persistent three-axis acceleration the
    // model does not expect (a mismatched model, not an isolated outlier).
    if (i >= 200) s.acc += Vec3(12.0, -12.0, 12.0) * ((i / 20) % 2 == 0 ? 1.0 : -1.0);
    ctx.stanceSamples = static_cast<std::size_t>(i);
    oekf.step(s, 0.01, ctx);
    if (i < 200) {
      EXPECT_DOUBLE_EQ(oekf.info().fading, 1.0) << i;
    }
    maxMu = std::max(maxMu, oekf.info().fading);
    diverged += oekf.info().diverged ? 1 : 0;
  }
  EXPECT_GT(diverged, 0);
  EXPECT_GT(maxMu, 1.5);
  EXPECT_LE(maxMu, h.oekf.muMax);
}

TEST(Oekf, SageHusaRConvergesToTheTrueR) {
  // A synthetic sequence: the foot is truly still, the velocity measurement
  // noise is white with a known sigma, injected as velocity noise the filter
  // sees through its innovation. With the clamps opened, R must converge.
  FilterHarness h;
  h.oekf.rMin = 1e-8;
  h.oekf.rMax = 1.0;
  h.oekf.outlierTest = false;
  h.oekf.divergenceTest = false;
  h.oekf.skipFirstUpdates = 0;
  h.oekf.b = 0.995;
  h.kf.sigmaZupt = 0.05;       // R_0 far from the truth
  h.kf.noise.accNoise = 1e-6;  // velocity nearly constant between updates
  OekfEstimator oekf(h.kf, h.oekf, h.mag, kG);
  oekf.reset(h.init);
  const double trueSigma = 0.01;  // m/s
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  StepContext ctx;
  ctx.stance = true;
  Vec3 prevNoise = Vec3::Zero();
  for (int i = 0; i < 20000; ++i) {
    // Velocity noise appears as a change of integrated velocity: acc = dv/dt.
    const Vec3 noise = trueSigma * Vec3(n(rng), n(rng), n(rng));
    ImuSample s = stillSample(i * 0.01, Quat::Identity());
    s.acc += (noise - prevNoise) / 0.01;
    prevNoise = noise;
    ctx.stanceSamples = static_cast<std::size_t>(i);
    oekf.step(s, 0.01, ctx);
  }
  const Vec3 r = oekf.measurementNoise().diagonal();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(std::sqrt(r(i)), trueSigma, 0.25 * trueSigma) << i;
  }
}

TEST(Config, JsonRoundTripAndUnknownKeys) {
  PipelineConfig cfg;
  cfg.detector.type = DetectorType::Shoe;
  cfg.oekf.kappa = 2.5;
  cfg.kf.noise.accNoise = 0.07;
  const nlohmann::json j = toJson(cfg);
  const PipelineConfig back = configFromJson(j);
  EXPECT_EQ(toJson(back), j);
  EXPECT_EQ(back.detector.type, DetectorType::Shoe);
  // Partial objects keep defaults.
  const PipelineConfig partial = configFromJson(nlohmann::json::parse(R"({"oekf":{"lambda":5}})"));
  EXPECT_DOUBLE_EQ(partial.oekf.lambda, 5.0);
  EXPECT_DOUBLE_EQ(partial.oekf.kappa, OekfConfig{}.kappa);
  try {
    (void)configFromJson(nlohmann::json::parse(R"({"kf":{"sigmaZup":0.1}})"));
    FAIL() << "unknown key accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("kf.sigmaZup"), std::string::npos);
  }
  EXPECT_THROW((void)configFromJson(nlohmann::json::parse(R"({"kf":{"sigmaZupt":"x"}})")),
               std::invalid_argument);
}

}  // namespace
}  // namespace footnav
