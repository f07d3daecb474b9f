// Noise terms fitted to the Allan deviation of synthetic noise of known parameters
// (algorithms.md 9.1) and of the reference vector; report units and process noise.
#include "nav/analysis/noise_fit.hpp"
#include "synthetic_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace fa = footnav::analysis;

namespace {

constexpr double kTau0 = 0.01;
constexpr std::size_t kHour = 360000;

fa::NoiseTerms fitOf(const fa::test::NoiseSpec& s, std::size_t n, std::uint64_t seed) {
  const auto y = fa::test::makeNoise(s, n, kTau0, seed);
  return fa::fitNoiseTerms(fa::overlappingAllan(y, kTau0));
}

// One hour at 100 Hz, ten seeds each. The white-noise term is always within 10 %; the
// long-tau terms come from the last decade of the curve, where a single hour of a random
// walk or flicker can wander (Allan uncertainty 20-35 %), so one seed in ten may leave
// them unresolved, but a resolved value is never outside the tolerance.
constexpr int kSeeds = 10;

TEST(NoiseFit, WhiteNoiseAndBiasInstability) {
  // Gyro-like: N = 1e-3 rad/sqrt(s) (3.4 deg/sqrt(h)), B = 5e-4 rad/s (103 deg/h); the
  // -1/2 line meets the floor near 9 s, so one hour shows both.
  int resolvedB = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto t = fitOf({.white = 1e-3, .flicker = 5e-4}, kHour, seed);
    ASSERT_TRUE(t.whiteNoise.resolved()) << seed;
    EXPECT_NEAR(*t.whiteNoise.value / 1e-3, 1.0, 0.10) << seed;
    if (t.biasInstability.resolved()) {
      ++resolvedB;
      EXPECT_GT(*t.biasInstability.value, 5e-4 / 1.5) << seed;
      EXPECT_LT(*t.biasInstability.value, 5e-4 * 1.5) << seed;
    }
    EXPECT_FALSE(t.quantization.resolved()) << "100 Hz white noise shows no -1 slope";
    EXPECT_FALSE(t.randomWalk.resolved()) << "no random walk was generated";
  }
  EXPECT_GE(resolvedB, kSeeds - 1);
}

TEST(NoiseFit, WhiteNoiseAndRandomWalk) {
  // Accelerometer-like with g on the axis: N = 1e-3 m/s/sqrt(s), K = 8.7e-5 m/s^2/sqrt(s)
  // (the -1/2 and +1/2 lines cross at 20 s).
  int resolvedK = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto t =
        fitOf({.white = 1e-3, .randomWalk = 8.7e-5, .offset = 9.80665}, kHour, 100 + seed);
    ASSERT_TRUE(t.whiteNoise.resolved()) << seed;
    EXPECT_NEAR(*t.whiteNoise.value / 1e-3, 1.0, 0.10) << seed;
    if (t.randomWalk.resolved()) {
      ++resolvedK;
      EXPECT_NEAR(*t.randomWalk.value / 8.7e-5, 1.0, 0.35) << seed;
    }
    EXPECT_FALSE(t.biasInstability.resolved()) << "white + random walk has no flat floor";
  }
  EXPECT_GE(resolvedK, kSeeds - 1);
}

TEST(NoiseFit, ReferenceVectorParameters) {
  // refvectors/README.md: N = 0.01 unit/sqrt(Hz), K = 2e-4 unit/s/sqrt(Hz).
  std::ifstream in(std::string(FOOTNAV_TEST_DATA) + "/refvectors/wavelet/adev_input.csv");
  std::vector<double> y;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#' && line != "y") y.push_back(std::stod(line));
  }
  const auto t = fa::fitNoiseTerms(fa::overlappingAllan(y, kTau0));
  ASSERT_TRUE(t.whiteNoise.resolved());
  EXPECT_NEAR(*t.whiteNoise.value / 0.01, 1.0, 0.10);
  ASSERT_TRUE(t.randomWalk.resolved());
  EXPECT_NEAR(*t.randomWalk.value / 2e-4, 1.0, 0.35);
  EXPECT_FALSE(t.biasInstability.resolved());
}

TEST(NoiseFit, ShortRecordLeavesLongTermsUnresolved) {
  const auto t = fitOf({.white = 1e-3, .flicker = 5e-4}, 3000, 8);  // 30 s
  ASSERT_TRUE(t.whiteNoise.resolved());
  EXPECT_NEAR(*t.whiteNoise.value / 1e-3, 1.0, 0.10);
  EXPECT_FALSE(t.randomWalk.resolved());
  const auto j = fa::reportTerms(fa::SensorKind::Gyroscope, t);
  EXPECT_TRUE(j.at("rate_random_walk_deg_per_h_per_sqrt_h").is_null());
  EXPECT_TRUE(j.at("quantization_urad").is_null());
}

TEST(NoiseFit, QuantizationNoiseIsResolvedWhereItDominates) {
  // IEEE 952 quantization model: the angle carries an i.i.d. uniform rounding error e of
  // step S, y_k = (e_k - e_{k-1}) / tau0, sigma^2 = 3 Q^2 / tau^2 with Q = S / sqrt(12).
  const double step = 1e-4;  // rad
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-0.5 * step, 0.5 * step);
  std::vector<double> y(kHour / 4);
  double prev = u(rng);
  for (auto& v : y) {
    const double e = u(rng);
    v = (e - prev) / kTau0;
    prev = e;
  }
  const auto t = fa::fitNoiseTerms(fa::overlappingAllan(y, kTau0));
  ASSERT_TRUE(t.quantization.resolved());
  EXPECT_NEAR(*t.quantization.value / (step / std::sqrt(12.0)), 1.0, 0.1);
  EXPECT_FALSE(t.whiteNoise.resolved());
}

TEST(NoiseFit, ReportUnitsAreTheSeedPapers) {
  fa::NoiseTerms t;
  t.whiteNoise.value = 1.0 / 60.0 * 3.14159265358979323846 / 180.0;   // 1 deg/sqrt(h)
  t.biasInstability.value = 3.14159265358979323846 / 180.0 / 3600.0;  // 1 deg/h
  t.randomWalk.value = 1e-5;
  t.quantization.value = 1.2e-6;
  const auto g = fa::reportTerms(fa::SensorKind::Gyroscope, t);
  EXPECT_NEAR(g.at("angle_random_walk_deg_per_sqrt_h").get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(g.at("bias_instability_deg_per_h").get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(g.at("rate_random_walk_deg_per_h_per_sqrt_h").get<double>(),
              1e-5 * 180.0 / 3.14159265358979323846 * std::pow(3600.0, 1.5), 1e-9);
  EXPECT_NEAR(g.at("quantization_urad").get<double>(), 1.2, 1e-12);
  fa::NoiseTerms a;
  a.whiteNoise.value = 7.4e-4;  // m/s/sqrt(s) -> 0.0444 m/s/sqrt(h) (Table 2 range)
  a.biasInstability.value = 1e-3;
  a.randomWalk.value = 3e-5;
  const auto j = fa::reportTerms(fa::SensorKind::Accelerometer, a);
  EXPECT_NEAR(j.at("velocity_random_walk_m_per_s_per_sqrt_h").get<double>(), 0.0444, 1e-12);
  EXPECT_NEAR(j.at("bias_instability_m_per_s_per_h").get<double>(), 3.6, 1e-12);
  EXPECT_NEAR(j.at("acceleration_random_walk_m_per_s_per_h_1_5").get<double>(), 3e-5 * 216000.0,
              1e-9);
  EXPECT_TRUE(j.at("quantization_m_per_s").is_null());
  const auto m = fa::reportTerms(fa::SensorKind::Magnetometer, a);
  EXPECT_EQ(m.size(), 2u);
  EXPECT_NEAR(m.at("white_noise_uT_per_sqrt_hz").get<double>(), 7.4e-4, 1e-15);
}

TEST(NoiseFit, ProcessNoiseFragmentUsesProcessNoiseKeys) {
  std::array<fa::NoiseTerms, 3> acc, gyro;
  for (int i = 0; i < 3; ++i) {
    acc[i].whiteNoise.value = 1e-3 * (i + 1);
    gyro[i].whiteNoise.value = 2e-4;
  }
  acc[0].randomWalk.value = 5e-5;
  const auto j = fa::processNoiseJson(acc, gyro, 10.0);
  const auto& n = j.at("kf").at("noise");
  EXPECT_NEAR(n.at("accNoise").get<double>(), 10.0 * 1e-3 * std::sqrt(14.0 / 3.0), 1e-15);
  EXPECT_NEAR(n.at("gyroNoise").get<double>(), 2e-3, 1e-15);
  EXPECT_NEAR(n.at("accBiasWalk").get<double>(), 5e-4, 1e-15);
  EXPECT_FALSE(n.contains("gyroBiasWalk")) << "unresolved: the configured default stays";
}

TEST(NoiseFit, ModelAdevAddsTheResolvedTerms) {
  fa::NoiseTerms t;
  t.whiteNoise.value = 0.01;
  t.randomWalk.value = 2e-4;
  EXPECT_NEAR(fa::modelAdev(t, 4.0), std::sqrt(1e-4 / 4.0 + 4e-8 * 4.0 / 3.0), 1e-15);
}

}  // namespace

namespace {

TEST(NoiseFit, PureWhiteNoiseResolvesOnlyWhiteNoise) {
  // A -1 slope in the scatter of the last points is no quantization: terms are searched
  // in their order along tau (Q before N), so it cannot take the white noise's place.
  for (int seed = 1; seed <= 5; ++seed) {
    const auto t = fitOf({.white = 5e-3}, kHour, 200 + seed);
    ASSERT_TRUE(t.whiteNoise.resolved()) << seed;
    EXPECT_NEAR(*t.whiteNoise.value / 5e-3, 1.0, 0.05) << seed;
    EXPECT_FALSE(t.quantization.resolved()) << seed;
    EXPECT_FALSE(t.biasInstability.resolved()) << seed;
    EXPECT_FALSE(t.randomWalk.resolved()) << seed;
  }
}

}  // namespace
