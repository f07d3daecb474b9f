// Reading the noise terms off the Allan deviation (algorithms.md 9.1).
#include "nav/analysis/noise_fit.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace footnav::analysis {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;
constexpr double kBiasFactor = 0.6643;  // sqrt(2 ln2 / pi), IEEE 952

enum Term { kQ = 0, kN = 1, kB = 2, kK = 3, kTerms = 4 };
constexpr double kSlope[kTerms] = {-1.0, -0.5, 0.0, 0.5};

/// Variance of term `which` with coefficient c at tau (the model of NoiseTerms).
double termVariance(int which, double c, double tau) {
  switch (which) {
    case kQ:
      return 3.0 * c * c / (tau * tau);
    case kN:
      return c * c / tau;
    case kB:
      return kBiasFactor * kBiasFactor * c * c;
    default:
      return c * c * tau / 3.0;
  }
}

/// Coefficient from the fixed-slope line sigma = A tau^s (algorithms.md 9.1 read-off).
double coefficientFromLine(int which, double a) {
  switch (which) {
    case kQ:
      return a / std::sqrt(3.0);  // Q = sigma(sqrt 3) on the -1 line
    case kN:
      return a;  // N = sigma(1 s) on the -1/2 line
    case kB:
      return a / kBiasFactor;  // B = floor / 0.6643
    default:
      return a * std::sqrt(3.0);  // K = sigma(3 s) on the +1/2 line
  }
}

/// Local slope d ln(sigma) / d ln(tau) by least squares over +-w neighbours.
std::vector<double> localSlopes(const std::vector<double>& lt, const std::vector<double>& ls,
                                int w) {
  const auto n = static_cast<int>(lt.size());
  std::vector<double> s(lt.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - w);
    const int b = std::min(n - 1, i + w);
    double mx = 0.0, my = 0.0;
    for (int k = a; k <= b; ++k) {
      mx += lt[k];
      my += ls[k];
    }
    const double cnt = b - a + 1;
    mx /= cnt;
    my /= cnt;
    double sxy = 0.0, sxx = 0.0;
    for (int k = a; k <= b; ++k) {
      sxy += (lt[k] - mx) * (ls[k] - my);
      sxx += (lt[k] - mx) * (lt[k] - mx);
    }
    s[static_cast<std::size_t>(i)] = sxx > 0.0 ? sxy / sxx : 0.0;
  }
  return s;
}

struct Region {
  std::size_t first = 0;
  std::size_t count = 0;
};

/// Longest run of points in [from, to) whose slope is within tol of `target`.
Region longestRun(const std::vector<double>& slope, double target, double tol, std::size_t from,
                  std::size_t to) {
  Region best, cur;
  for (std::size_t i = from; i < to; ++i) {
    if (std::abs(slope[i] - target) <= tol) {
      if (cur.count == 0) cur.first = i;
      ++cur.count;
      if (cur.count > best.count) best = cur;
    } else {
      cur.count = 0;
    }
  }
  return best;
}

/// Member of NoiseTerms holding term `which`.
FittedTerm NoiseTerms::*termMember(int which) {
  switch (which) {
    case kQ:
      return &NoiseTerms::quantization;
    case kN:
      return &NoiseTerms::whiteNoise;
    case kB:
      return &NoiseTerms::biasInstability;
    default:
      return &NoiseTerms::randomWalk;
  }
}

}  // namespace

NoiseTerms fitNoiseTerms(const AllanCurve& curve, const NoiseFitOptions& opt) {
  NoiseTerms out;
  std::vector<double> tau, var, lt, ls;
  for (const auto& p : curve.points) {
    if (!(p.adev > 0.0) || !std::isfinite(p.adev)) continue;
    tau.push_back(p.tau);
    var.push_back(p.adev * p.adev);
    lt.push_back(std::log(p.tau));
    ls.push_back(std::log(p.adev));
  }
  if (tau.size() < opt.minPoints) return out;
  const std::vector<double> slope = localSlopes(lt, ls, opt.slopeWindow);

  // Candidate regions in the order the terms can appear along tau (Q < N < B < K):
  // a -1 slope after the white noise, or a floor after the random walk, is scatter of
  // the long-tau estimates, not a term.
  const std::size_t n = slope.size();
  const double tol = opt.slopeTolerance;
  Region region[kTerms];
  region[kN] = longestRun(slope, kSlope[kN], tol, 0, n);
  const bool haveN = region[kN].count >= opt.minPoints;
  const std::size_t afterN = haveN ? region[kN].first + region[kN].count : 0;
  region[kQ] = longestRun(slope, kSlope[kQ], tol, 0, haveN ? region[kN].first : n);
  region[kK] = longestRun(slope, kSlope[kK], tol, afterN, n);
  const bool haveK = region[kK].count >= opt.minPoints;
  region[kB] =
      longestRun(slope, kSlope[kB], opt.flatTolerance, afterN, haveK ? region[kK].first : n);
  double coef[kTerms] = {};
  bool have[kTerms] = {};
  std::size_t used[kTerms] = {};
  for (int pass = 0; pass <= opt.refinements; ++pass) {
    double next[kTerms] = {};
    bool nextHave[kTerms] = {};
    for (int w = 0; w < kTerms; ++w) {
      if (region[w].count < opt.minPoints) continue;
      // ln A = mean(ln sigma_w - s ln tau) over the points where the term still holds
      // at least minShare of the variance once the other terms are removed.
      double sum = 0.0;
      used[w] = 0;
      for (std::size_t i = region[w].first; i < region[w].first + region[w].count; ++i) {
        double v = var[i];
        for (int o = 0; o < kTerms; ++o) {
          if (o != w && have[o]) v -= termVariance(o, coef[o], tau[i]);
        }
        if (pass > 0 && !(v >= opt.minShare * var[i])) continue;
        sum += 0.5 * std::log(v) - kSlope[w] * lt[i];
        ++used[w];
      }
      if (used[w] < opt.minPoints) continue;
      next[w] = coefficientFromLine(w, std::exp(sum / static_cast<double>(used[w])));
      nextHave[w] = true;
    }
    std::copy(std::begin(next), std::end(next), std::begin(coef));
    std::copy(std::begin(nextHave), std::end(nextHave), std::begin(have));
  }
  for (int w = 0; w < kTerms; ++w) {
    if (!have[w]) continue;
    FittedTerm& t = out.*termMember(w);
    t.value = coef[w];
    t.tauFrom = tau[region[w].first];
    t.tauTo = tau[region[w].first + region[w].count - 1];
    t.points = used[w];
  }
  return out;
}

double modelAdev(const NoiseTerms& t, double tau) {
  double v = 0.0;
  for (int w = 0; w < kTerms; ++w) {
    const auto& f = t.*termMember(w);
    if (f.value) v += termVariance(w, *f.value, tau);
  }
  return std::sqrt(v);
}

std::vector<ReportRow> reportRows(SensorKind kind, const NoiseTerms& t) {
  auto scaled = [](const FittedTerm& f, double k) -> std::optional<double> {
    if (!f.value) return std::nullopt;
    return *f.value * k;
  };
  const double h = 3600.0;
  switch (kind) {
    case SensorKind::Gyroscope:
      return {
          {"angle_random_walk_deg_per_sqrt_h", "angle random walk", "deg/sqrt(h)",
           scaled(t.whiteNoise, kRadToDeg * 60.0)},
          {"bias_instability_deg_per_h", "bias instability", "deg/h",
           scaled(t.biasInstability, kRadToDeg * h)},
          {"rate_random_walk_deg_per_h_per_sqrt_h", "rate random walk", "deg/h/sqrt(h)",
           scaled(t.randomWalk, kRadToDeg * h * 60.0)},
          {"quantization_urad", "quantization", "urad", scaled(t.quantization, 1e6)},
      };
    case SensorKind::Accelerometer:
      return {
          {"velocity_random_walk_m_per_s_per_sqrt_h", "velocity random walk", "m/s/sqrt(h)",
           scaled(t.whiteNoise, 60.0)},
          {"bias_instability_m_per_s_per_h", "bias instability", "m/s/h",
           scaled(t.biasInstability, h)},
          {"acceleration_random_walk_m_per_s_per_h_1_5", "acceleration random walk", "m/s/h^1.5",
           scaled(t.randomWalk, h * 60.0)},
          {"quantization_m_per_s", "quantization", "m/s", scaled(t.quantization, 1.0)},
      };
    case SensorKind::Magnetometer:
      return {
          {"white_noise_uT_per_sqrt_hz", "white noise", "uT/sqrt(Hz)", scaled(t.whiteNoise, 1.0)},
          {"bias_instability_uT", "bias instability", "uT", scaled(t.biasInstability, 1.0)},
      };
  }
  return {};
}

nlohmann::json reportTerms(SensorKind kind, const NoiseTerms& t) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& r : reportRows(kind, t)) {
    j[r.key] = r.value ? nlohmann::json(*r.value) : nlohmann::json(nullptr);
  }
  return j;
}

nlohmann::json processNoiseJson(const std::array<NoiseTerms, 3>& acc,
                                const std::array<NoiseTerms, 3>& gyro, double inflation) {
  auto rms = [](const std::array<NoiseTerms, 3>& triad,
                const FittedTerm NoiseTerms::*member) -> std::optional<double> {
    double s = 0.0;
    int n = 0;
    for (const auto& axis : triad) {
      const auto& f = axis.*member;
      if (!f.value) continue;
      s += *f.value * *f.value;
      ++n;
    }
    if (n == 0) return std::nullopt;
    return std::sqrt(s / n);
  };
  nlohmann::json noise = nlohmann::json::object();
  auto put = [&](const char* key, std::optional<double> v) {
    if (v) noise[key] = *v * inflation;
  };
  put("accNoise", rms(acc, &NoiseTerms::whiteNoise));
  put("gyroNoise", rms(gyro, &NoiseTerms::whiteNoise));
  put("accBiasWalk", rms(acc, &NoiseTerms::randomWalk));
  put("gyroBiasWalk", rms(gyro, &NoiseTerms::randomWalk));
  return {{"kf", {{"noise", noise}}}};
}

}  // namespace footnav::analysis
