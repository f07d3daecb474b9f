// Wavelet transform and wden against the PyWavelets reference vectors
// (tests/data/refvectors/README.md), and the filter identities of algorithms.md 10.1.
#include "nav/analysis/wavelet.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fa = footnav::analysis;

namespace {

const std::string kDir = std::string(FOOTNAV_TEST_DATA) + "/refvectors/wavelet/";
constexpr double kRelTol = 1e-9;

/// Columns of a CSV file with one header line, by name.
std::map<std::string, std::vector<double>> readCsv(const std::string& path,
                                                   std::vector<std::string>* order = nullptr) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(ls, cell, ',') && i < names.size(); ++i) {
      cols[names[i]].push_back(std::stod(cell));
    }
  }
  if (order) *order = names;
  return cols;
}

/// |a - b| <= tol * max(|b|, scale): relative, with the signal's scale as the floor so
/// that values that are zero in the reference are compared sensibly.
void expectClose(const std::vector<double>& got, const std::vector<double>& want, double scale,
                 const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  double worst = 0.0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    const double err = std::abs(got[i] - want[i]) / std::max(std::abs(want[i]), scale);
    if (err > worst) {
      worst = err;
      at = i;
    }
  }
  EXPECT_LE(worst, kRelTol) << what << " worst at " << at << ": " << got[at] << " vs " << want[at];
}

double rmsOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

/// "rigrsure_s_sln_5" -> options.
fa::WdenOptions parseSetting(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream ss(name);
  for (std::string p; std::getline(ss, p, '_');) parts.push_back(p);
  EXPECT_EQ(parts.size(), 4u) << name;
  fa::WdenOptions o;
  o.wavelet = "db6";
  o.rule = fa::thresholdRuleFromString(parts[0]);
  o.soft = parts[1] == "s";
  o.scaling = fa::noiseScalingFromString(parts[2]);
  o.level = std::stoi(parts[3]);
  o.levelCheck = fa::LevelCheck::AllowAboveMax;  // "short" goes above the useful maximum
  return o;
}

const nlohmann::json& details() {
  static const nlohmann::json j = [] {
    std::ifstream in(kDir + "wden_details.json");
    return nlohmann::json::parse(in);
  }();
  return j;
}

class RefSignal : public ::testing::TestWithParam<std::string> {};

TEST_P(RefSignal, WavedecMatchesPywtCoefficients) {
  const auto cols = readCsv(kDir + "wden_" + GetParam() + ".csv");
  const auto& x = cols.at("x");
  const auto& ref = details().at(GetParam()).at("wavedec_db6_level5");
  const auto w = fa::waveletByName("db6");
  const auto dec = fa::wavedec(x, w, 5, fa::LevelCheck::AllowAboveMax);
  ASSERT_EQ(dec.coeffs.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const auto want = ref[i].get<std::vector<double>>();
    expectClose(dec.coeffs[i], want, rmsOf(want),
                GetParam() + " coeffs[" + std::to_string(i) + "]");
  }
  // Perfect reconstruction of the untouched coefficients.
  expectClose(fa::waverec(dec, w), x, rmsOf(x), GetParam() + " waverec");
}

TEST_P(RefSignal, WdenEveryColumnAndThresholds) {
  std::vector<std::string> names;
  const auto cols = readCsv(kDir + "wden_" + GetParam() + ".csv", &names);
  const auto& x = cols.at("x");
  int checked = 0;
  for (const auto& name : names) {
    if (name == "x") continue;
    const auto opt = parseSetting(name);
    const auto res = fa::wden(x, opt);
    expectClose(res.signal, cols.at(name), rmsOf(x), GetParam() + " " + name);
    const auto& d = details().at(GetParam()).at(name);
    const auto thr = d.at("thresholds_finest_first").get<std::vector<double>>();
    expectClose(res.thresholds, thr, 0.0, GetParam() + " " + name + " thresholds");
    const auto lens = d.at("coefficient_lengths").get<std::vector<std::size_t>>();
    EXPECT_EQ(res.coefficientLengths, lens) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
}

INSTANTIATE_TEST_SUITE_P(Refvectors, RefSignal,
                         ::testing::Values("sines", "steps", "short", "xio_az"));

TEST(Wavelet, Db6FiltersAreAlgorithmsMd101Exactly) {
  const double lod[12] = {-0.0010773010853084796, 0.0047772575109455108, 0.00055384220116149613,
                          -0.03158203931748603,   0.027522865530305727,  0.097501605587323043,
                          -0.12976686756726194,   -0.22626469396543983,  0.31525035170919763,
                          0.75113390802109536,    0.49462389039845306,   0.11154074335010947};
  const auto w = fa::waveletByName("db6");
  ASSERT_EQ(w.length(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(w.decLo[k], lod[k]) << k;
    EXPECT_EQ(w.recLo[k], lod[11 - k]) << k;
    EXPECT_EQ(w.decHi[k], (k % 2 == 1 ? 1.0 : -1.0) * lod[11 - k]) << k;
    EXPECT_EQ(w.recHi[k], (k % 2 == 0 ? 1.0 : -1.0) * lod[k]) << k;
  }
}

TEST(Wavelet, EveryFamilyMemberIsOrthonormalWithVanishingMoments) {
  for (const auto& name : fa::waveletNames()) {
    const auto w = fa::waveletByName(name);
    const std::size_t L = w.length();
    const double sum = std::accumulate(w.recLo.begin(), w.recLo.end(), 0.0);
    EXPECT_NEAR(sum, std::sqrt(2.0), 1e-12) << name;
    for (std::size_t shift = 0; shift < L; shift += 2) {
      double dot = 0.0;
      for (std::size_t k = 0; k + shift < L; ++k) dot += w.recLo[k] * w.recLo[k + shift];
      EXPECT_NEAR(dot, shift == 0 ? 1.0 : 0.0, 1e-12) << name << " shift " << shift;
    }
    // dbN and symN have N = L/2 vanishing moments of the high-pass.
    for (std::size_t p = 0; p < L / 2; ++p) {
      double m = 0.0;
      double scale = 0.0;
      for (std::size_t k = 0; k < L; ++k) {
        const double kp = std::pow(static_cast<double>(k) / static_cast<double>(L), p);
        m += w.decHi[k] * kp;
        scale += std::abs(w.decHi[k] * kp);
      }
      EXPECT_LE(std::abs(m), 1e-10 * scale) << name << " moment " << p;
    }
  }
}

TEST(Wavelet, PerfectReconstructionForEveryWaveletAndOddLengths) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (const auto& name : fa::waveletNames()) {
    const auto w = fa::waveletByName(name);
    for (std::size_t n : {std::size_t{997}, std::size_t{1024}}) {
      std::vector<double> x(n);
      for (double& v : x) v = g(rng);
      const int J = std::min(4, fa::dwtMaxLevel(n, w.length()));
      const auto dec = fa::wavedec(x, w, J);
      expectClose(fa::waverec(dec, w), x, 1.0, name + " n=" + std::to_string(n));
    }
  }
}

TEST(Wavelet, LengthsFollowAlgorithmsMd102) {
  const auto w = fa::waveletByName("db6");
  std::vector<double> x(1000, 1.0);
  const auto dec = fa::wavedec(x, w, 4);
  EXPECT_EQ(dec.detail(1).size(), 505u);
  EXPECT_EQ(dec.detail(2).size(), 258u);
  EXPECT_EQ(dec.detail(3).size(), 134u);
  EXPECT_EQ(dec.detail(4).size(), 72u);
  EXPECT_EQ(fa::dwtMaxLevel(1000, 12), 6);
  EXPECT_EQ(fa::dwtMaxLevel(100, 12), 3);
  EXPECT_EQ(fa::dwtMaxLevel(10, 12), 0);
  EXPECT_EQ(fa::minSamplesForLevel(3, 12), 88u);
}

TEST(Wavelet, TooFewSamplesIsAClearError) {
  const std::vector<double> x(100, 0.5);
  try {
    (void)fa::wavedec(x, fa::waveletByName("db6"), 4);
    FAIL() << "no exception";
  } catch (const fa::InsufficientSamplesError& e) {
    EXPECT_EQ(e.needed(), 176u);
    EXPECT_EQ(e.have(), 100u);
    EXPECT_NE(std::string(e.what()).find("needs at least 176 samples"), std::string::npos)
        << e.what();
  }
  fa::WdenOptions o;
  o.level = 4;
  EXPECT_THROW((void)fa::wden(x, o), fa::InsufficientSamplesError);
  EXPECT_THROW((void)fa::wavedec({}, fa::waveletByName("db6"), 1), std::invalid_argument);
  EXPECT_THROW((void)fa::wavedec(x, fa::waveletByName("db6"), 0), std::invalid_argument);
  EXPECT_THROW((void)fa::waveletByName("db21"), std::invalid_argument);
  EXPECT_THROW((void)fa::thresholdRuleFromString("universal"), std::invalid_argument);
  EXPECT_THROW((void)fa::noiseScalingFromString("abc"), std::invalid_argument);
}

TEST(Wavelet, RigrsureMatchesBruteForceSure) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::vector<double> x(300);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = g(rng) + (i % 50 == 0 ? 6.0 : 0.0);
  const double t = fa::thselect(x, fa::ThresholdRule::Rigrsure);
  // SURE(t) = n - 2 #{|x| <= t} + sum min(x^2, t^2), minimised over t in {|x_i|}.
  auto sure = [&](double th) {
    double s = static_cast<double>(x.size());
    for (double v : x) {
      if (std::abs(v) <= th) s -= 2.0;
      s += std::min(v * v, th * th);
    }
    return s;
  };
  double best = sure(t);
  for (double v : x) EXPECT_GE(sure(std::abs(v)), best - 1e-9);
}

TEST(Wavelet, ConstantSignalIsKeptExactly) {
  const std::vector<double> x(500, 9.81);
  fa::WdenOptions o;
  o.level = 4;
  const auto r = fa::wden(x, o);
  expectClose(r.signal, x, 1.0, "constant");
}

}  // namespace

namespace {

TEST(Wavelet, OtherFamilyMembersMatchPywt) {
  // tests/nav/analysis/data/pywt_wavedec_families.json: PyWavelets 1.1.1 wavedec of a
  // 301-sample (odd) random walk for dbN and symN. PyWavelets' symN tables carry ~1e-12
  // rounding (ours are the 80-digit values), still far inside 1e-9.
  std::ifstream in(std::string(FOOTNAV_TEST_DATA) +
                   "/../nav/analysis/data/pywt_wavedec_families.json");
  ASSERT_TRUE(in.good());
  const auto j = nlohmann::json::parse(in);
  const auto x = j.at("x").get<std::vector<double>>();
  int checked = 0;
  for (const auto& c : j.at("cases")) {
    const auto name = c.at("wavelet").get<std::string>();
    const auto w = fa::waveletByName(name);
    const auto dec = fa::wavedec(x, w, c.at("level").get<int>());
    const auto& ref = c.at("coeffs");
    ASSERT_EQ(dec.coeffs.size(), ref.size()) << name;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const auto want = ref[i].get<std::vector<double>>();
      expectClose(dec.coeffs[i], want, rmsOf(want), name + " coeffs[" + std::to_string(i) + "]");
    }
    expectClose(fa::waverec(dec, w), x, rmsOf(x), name + " waverec");
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

}  // namespace
