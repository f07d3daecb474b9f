// Sensor error model, magnetometer, determinism and metadata of the simulator.
#include "nav/sim/random.hpp"
#include "nav/sim/sensor_model.hpp"
#include "nav/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace footnav::sim {
namespace {

NoiseModel onlyWhite() {
  NoiseModel n = NoiseModel::ideal();
  n.enabled = true;
  n.accNoiseDensity = 7.1e-4;
  n.gyrNoiseDensity = 1.29e-4;
  n.magNoise = 0.2;
  return n;
}

double stdOf(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v;
  m /= static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

/// Errors an ImuErrorModel adds to zero readings, `n` samples, axis x of acc.
std::vector<double> accErrors(const NoiseModel& m, double rate, std::size_t n, std::uint64_t seed) {
  Rng rng(seed, 7);
  Rng calib(seed, 8);
  ImuErrorModel model(m, rate, rng, calib);
  std::vector<double> out;
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 acc = Vec3::Zero();
    Vec3 gyr = Vec3::Zero();
    model.addErrors(acc, gyr, rng);
    out.push_back(acc.x());
  }
  return out;
}

TEST(SimNoise, PaperModelIsTheDefaultAndIdealHasNoErrors) {
  EXPECT_TRUE(NoiseModel::paper() == NoiseModel{});
  const NoiseModel i = NoiseModel::ideal();
  EXPECT_FALSE(i.enabled);
  EXPECT_EQ(i.accNoiseDensity, 0.0);
  EXPECT_EQ(i.accTurnOnBias, 0.0);
  // Table 2-3 conversions (algorithms.md 9.1): VRW m/s/sqrt(h) / 60, ARW deg/sqrt(h) / 60.
  const NoiseModel p = NoiseModel::paper();
  EXPECT_NEAR(p.accNoiseDensity, (0.040361 + 0.044576 + 0.043489) / 3 / 60, 1e-5);
  EXPECT_NEAR(p.gyrNoiseDensity, (0.43234 + 0.46484 + 0.43525) / 3 / 60 * kDegToRad, 1e-6);
  EXPECT_NEAR(p.gyrBiasInstability, (16.296 + 10.872 + 13.737) / 3 / 3600 * kDegToRad, 1e-6);
  EXPECT_NEAR(p.accBiasInstability, 1.0858 / 3600, 1e-5);
  EXPECT_NEAR(p.accRandomWalk, (7.8644 + 6.5712) / 2 / std::pow(3600.0, 1.5), 1e-6);
  EXPECT_DOUBLE_EQ(p.accRange, 50.0);
  EXPECT_DOUBLE_EQ(p.gyrRange * kRadToDeg, 450.0);
}

TEST(SimNoise, WhiteNoiseMatchesTheDensity) {
  SimConfig c;
  c.route = "corridor";
  c.noise = onlyWhite();
  const SimResult r = simulate(c);
  ASSERT_EQ(r.states.size(), r.log.samples.size());
  const double dip = 60.0 * kDegToRad;
  const Vec3 earth = 50.0 * Vec3(0.0, std::cos(dip), -std::sin(dip));
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> ea;
    std::vector<double> eg;
    std::vector<double> em;
    for (std::size_t k = 0; k < r.log.samples.size(); ++k) {
      ea.push_back(r.log.samples[k].acc[axis] - r.states[k].acc[axis]);
      eg.push_back(r.log.samples[k].gyr[axis] - r.states[k].gyr[axis]);
      em.push_back(r.log.samples[k].mag[axis] - (r.states[k].q.conjugate() * earth)[axis]);
    }
    EXPECT_NEAR(stdOf(ea) / (7.1e-4 * 10.0), 1.0, 0.05) << "axis " << axis;
    EXPECT_NEAR(stdOf(eg) / (1.29e-4 * 10.0), 1.0, 0.05) << "axis " << axis;
    EXPECT_NEAR(stdOf(em) / 0.2, 1.0, 0.05) << "axis " << axis;
  }
}

TEST(SimNoise, WhiteNoiseScalesWithTheRate) {
  NoiseModel m = NoiseModel::ideal();
  m.enabled = true;
  m.accNoiseDensity = 1e-3;
  EXPECT_NEAR(stdOf(accErrors(m, 400.0, 40000, 3)) / (1e-3 * 20.0), 1.0, 0.03);
}

TEST(SimNoise, BiasInstabilityIsAStationaryGaussMarkovProcess) {
  NoiseModel m = NoiseModel::ideal();
  m.enabled = true;
  m.accBiasInstability = 3e-4;
  m.biasCorrelationTime = 1.0;
  const std::vector<double> e = accErrors(m, 100.0, 400000, 5);
  EXPECT_NEAR(stdOf(e) / 3e-4, 1.0, 0.1);
  // Lag-1 s autocorrelation exp(-1) of a first-order Markov process.
  double c0 = 0.0;
  double c100 = 0.0;
  for (std::size_t i = 0; i + 100 < e.size(); ++i) {
    c0 += e[i] * e[i];
    c100 += e[i] * e[i + 100];
  }
  EXPECT_NEAR(c100 / c0, std::exp(-1.0), 0.08);
}

TEST(SimNoise, BiasRandomWalkIncrementsMatchTheDensity) {
  NoiseModel m = NoiseModel::ideal();
  m.enabled = true;
  m.accRandomWalk = 2e-4;
  const std::vector<double> e = accErrors(m, 100.0, 20000, 9);
  std::vector<double> d;
  for (std::size_t i = 1; i < e.size(); ++i) d.push_back(e[i] - e[i - 1]);
  EXPECT_NEAR(stdOf(d) / (2e-4 / 10.0), 1.0, 0.05);
  EXPECT_EQ(e[0], 0.0);  // the walk starts at zero
}

TEST(SimNoise, TurnOnBiasIsConstantAndDrawnPerSeed) {
  NoiseModel m = NoiseModel::ideal();
  m.enabled = true;
  m.accTurnOnBias = 0.02;
  std::vector<double> first;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const std::vector<double> e = accErrors(m, 100.0, 3, seed);
    EXPECT_EQ(e[0], e[2]);
    first.push_back(e[0]);
  }
  EXPECT_NEAR(stdOf(first) / 0.02, 1.0, 0.12);
}

TEST(SimNoise, QuantizationAndSaturation) {
  SimConfig c;
  c.noise = NoiseModel::paper();
  c.noise.accRange = 15.0;  // low enough that swings saturate
  const SimResult r = simulate(c);
  int clamped = 0;
  for (const ImuSample& s : r.log.samples) {
    for (int i = 0; i < 3; ++i) {
      const double qa = s.acc[i] / c.noise.accQuantum;
      const double qg = s.gyr[i] / c.noise.gyrQuantum;
      if (std::abs(s.acc[i]) < 15.0) {
        EXPECT_NEAR(qa, std::round(qa), 1e-6);
      }
      EXPECT_NEAR(qg, std::round(qg), 1e-6);
      EXPECT_LE(std::abs(s.acc[i]), 15.0);
      clamped += std::abs(s.acc[i]) == 15.0;
    }
  }
  EXPECT_GT(clamped, 0);
}

TEST(SimNoise, StanceReadsOnlyTheErrorsOfTheModel) {
  // With the paper model the still start reads g plus small errors.
  const SimResult r = simulate(SimConfig{});
  const ImuSample& s = r.log.samples[50];
  EXPECT_NEAR(s.acc.z(), kStandardGravity, 0.15);
  EXPECT_LT(s.gyr.norm(), 0.02);
}

TEST(SimNoise, MagnetometerReadsTheEarthFieldInTheBody) {
  SimConfig c;
  c.noise = NoiseModel::ideal();
  c.magneticFieldUt = 48.0;
  c.magneticDipDeg = 55.0;
  const SimResult r = simulate(c);
  EXPECT_TRUE(r.log.hasMag);
  const Vec3 n = 48.0 * Vec3(0.0, std::cos(55.0 * kDegToRad), -std::sin(55.0 * kDegToRad));
  for (std::size_t k = 0; k < r.log.samples.size(); k += 7) {
    EXPECT_LT((r.log.samples[k].mag - r.states[k].q.conjugate() * n).norm(), 1e-12);
  }
  // Start: foot yaw 161 deg, so the heading of the field in the body is north.
  const Vec3 m0 = r.states[0].q * r.log.samples[0].mag;
  EXPECT_NEAR(std::atan2(m0.x(), m0.y()), 0.0, 1e-12);
  c.magnetometer = false;
  const SimResult off = simulate(c);
  EXPECT_FALSE(off.log.hasMag);
  for (const ImuSample& s : off.log.samples) EXPECT_FALSE(s.hasMag());
}

bool sameBytes(const SimResult& a, const SimResult& b) {
  if (a.log.samples.size() != b.log.samples.size()) return false;
  for (std::size_t k = 0; k < a.log.samples.size(); ++k) {
    const ImuSample& x = a.log.samples[k];
    const ImuSample& y = b.log.samples[k];
    if (std::memcmp(&x.t, &y.t, sizeof(double)) != 0 || x.seq != y.seq ||
        std::memcmp(x.acc.data(), y.acc.data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(x.gyr.data(), y.gyr.data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(x.mag.data(), y.mag.data(), 3 * sizeof(double)) != 0) {
      return false;
    }
  }
  return a.log.meta == b.log.meta;
}

TEST(SimNoise, SameSeedSameBytesOtherSeedOtherNoise) {
  SimConfig c;
  c.faults = FaultConfig::parse("spikes=3,slips=2,lost=7,jitter=100,mag=1");
  const SimResult a = simulate(c);
  const SimResult b = simulate(c);
  EXPECT_TRUE(sameBytes(a, b));
  c.seed = 2;
  const SimResult d = simulate(c);
  EXPECT_FALSE(sameBytes(a, d));
  EXPECT_NE(a.log.samples[10].acc, d.log.samples[10].acc);
  EXPECT_EQ(metaValue(d.log.meta, "seed"), "2");
  // The noise of one seed does not depend on which faults are switched on.
  c.seed = 1;
  c.faults = FaultConfig::parse("spikes=3");
  const SimResult e = simulate(c);
  c.faults = {};
  const SimResult f = simulate(c);
  int differ = 0;
  for (std::size_t k = 0; k < f.log.samples.size(); ++k) {
    differ += e.log.samples[k].acc != f.log.samples[k].acc;
    EXPECT_EQ(e.log.samples[k].mag, f.log.samples[k].mag);
  }
  EXPECT_EQ(differ, 3);
}

TEST(SimNoise, RandomNumbersArePortable) {
  // Fixed outputs of mt19937_64 through our own uniform/normal: if these
  // change, logs made with the same seed differ between builds.
  EXPECT_EQ(mixSeed(1, 0), 10451216379200822465ULL);
  Rng r(1, 0);
  EXPECT_DOUBLE_EQ(r.normal(), 0.08041642134045629);
  EXPECT_DOUBLE_EQ(r.normal(), 0.97271450413705274);
  EXPECT_DOUBLE_EQ(r.normal(), 0.96454752902531615);
  EXPECT_DOUBLE_EQ(r.normal(), 0.1366414605218029);
  EXPECT_EQ(r.uniform(), 0.11091316000070828);
  EXPECT_EQ(r.below(1000), 255u);
}

TEST(SimNoise, NormalGeneratorIsStandard) {
  Rng r(42, 3);
  double m = 0.0;
  double s2 = 0.0;
  double s4 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    m += x;
    s2 += x * x;
    s4 += x * x * x * x;
  }
  EXPECT_NEAR(m / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  EXPECT_NEAR(s4 / n, 3.0, 0.05);
}

TEST(SimNoise, MetadataNamesTheRun) {
  SimConfig c;
  c.seed = 77;
  const SimResult r = simulate(c);
  EXPECT_EQ(metaValue(r.log.meta, "rate_hz"), "100");
  EXPECT_EQ(metaValue(r.log.meta, "device").rfind("model=footnav-sim;fw=", 0), 0u);
  EXPECT_EQ(metaValue(r.log.meta, "route"), "paper");
  EXPECT_EQ(metaValue(r.log.meta, "seed"), "77");
  EXPECT_EQ(metaValue(r.log.meta, "noise"), "paper");
  EXPECT_EQ(metaValue(r.log.meta, "faults", "absent"), "absent");
  EXPECT_EQ(r.log.rateHz, 100.0);
  c.noise = NoiseModel::ideal();
  EXPECT_EQ(metaValue(simulate(c).log.meta, "noise"), "ideal");
  c.noise = NoiseModel::paper();
  c.noise.magNoise = 1.0;
  EXPECT_EQ(metaValue(simulate(c).log.meta, "noise"), "custom");
}

}  // namespace
}  // namespace footnav::sim
