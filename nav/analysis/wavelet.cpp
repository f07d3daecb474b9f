// DWT with half-sample symmetric extension and MATLAB wden (algorithms.md 10).
#include "nav/analysis/wavelet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace footnav::analysis {
namespace {

/// Index into x for the half-sample symmetric extension of period 2n
/// (... x1 x0 | x0 x1 ... x_{n-1} | x_{n-1} x_{n-2} ...), valid for any integer m,
/// including several reflections when n is shorter than the filter (pywt 'symmetric').
std::size_t symmetricIndex(std::ptrdiff_t m, std::size_t n) {
  const auto period = static_cast<std::ptrdiff_t>(2 * n);
  std::ptrdiff_t p = m % period;
  if (p < 0) p += period;
  const auto un = static_cast<std::ptrdiff_t>(n);
  return static_cast<std::size_t>(p < un ? p : period - 1 - p);
}

double median(std::vector<double> v) {
  const std::size_t n = v.size();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double hi = *mid;
  if (n % 2 == 1) return hi;
  const double lo = *std::max_element(v.begin(), mid);
  return 0.5 * (lo + hi);
}

double rigrsure(std::span<const double> x) {
  // algorithms.md 10.4: risk_k = (n - 2k + sum_{i<=k} w_i + (n - k) w_k) / n.
  const std::size_t n = x.size();
  std::vector<double> w(n);
  std::transform(x.begin(), x.end(), w.begin(), [](double v) { return v * v; });
  std::sort(w.begin(), w.end());
  const auto dn = static_cast<double>(n);
  double cum = 0.0;
  double bestRisk = std::numeric_limits<double>::infinity();
  std::size_t best = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    cum += w[k - 1];
    const auto dk = static_cast<double>(k);
    const double risk = (dn - 2.0 * dk + cum + (dn - dk) * w[k - 1]) / dn;
    if (risk < bestRisk) {  // first minimum, as MATLAB's min
      bestRisk = risk;
      best = k - 1;
    }
  }
  return std::sqrt(w[best]);
}

double heursure(std::span<const double> x) {
  // MATLAB thselect 'heursure': fixed form when the energy is close to pure noise.
  const auto n = static_cast<double>(x.size());
  const double hthr = std::sqrt(2.0 * std::log(n));
  double energy = 0.0;
  for (double v : x) energy += v * v;
  const double eta = (energy - n) / n;
  const double crit = std::pow(std::log2(n), 1.5) / std::sqrt(n);
  if (eta < crit) return hthr;
  return std::min(rigrsure(x), hthr);
}

void threshold(std::vector<double>& d, double t, bool soft) {
  for (double& v : d) {
    const double a = std::abs(v);
    if (soft) {
      v = a > t ? std::copysign(a - t, v) : 0.0;  // sign(x) max(|x| - t, 0)
    } else if (!(a > t)) {
      v = 0.0;  // MATLAB wthresh 'h': x .* (abs(x) > t)
    }
  }
}

}  // namespace

Wavelet Wavelet::fromRecLo(std::string name, std::span<const double> recLo) {
  Wavelet w;
  w.name = std::move(name);
  const std::size_t L = recLo.size();
  w.recLo.assign(recLo.begin(), recLo.end());
  w.decLo.resize(L);
  w.decHi.resize(L);
  w.recHi.resize(L);
  for (std::size_t k = 0; k < L; ++k) {
    w.decLo[k] = recLo[L - 1 - k];
    w.decHi[k] = (k % 2 == 1 ? 1.0 : -1.0) * recLo[k];  // (-1)^(k+1) Lo_R[k]
  }
  for (std::size_t k = 0; k < L; ++k) w.recHi[k] = w.decHi[L - 1 - k];
  return w;
}

int dwtMaxLevel(std::size_t n, std::size_t filterLength) {
  if (filterLength < 2 || n < filterLength - 1) return 0;
  // Integer form of floor(log2(n / (L - 1))): largest J with (L - 1) 2^J <= n.
  int level = 0;
  while (minSamplesForLevel(level + 1, filterLength) <= n) ++level;
  return level;
}

std::size_t minSamplesForLevel(int level, std::size_t filterLength) {
  return (filterLength - 1) << level;
}

std::size_t Decomposition::totalLength() const {
  std::size_t n = 0;
  for (const auto& c : coeffs) n += c.size();
  return n;
}

void dwt(std::span<const double> x, const Wavelet& w, std::vector<double>& cA,
         std::vector<double>& cD) {
  // pywt downsampling_convolution: out[k] = sum_j f[j] x[2k + 1 - j], k < floor((n+L-1)/2).
  const std::size_t n = x.size();
  const std::size_t L = w.length();
  const std::size_t outLen = (n + L - 1) / 2;
  // Extended copy covering indices -(L-1) .. n+L-2, so the inner loop has no branches.
  std::vector<double> ext(n + 2 * (L - 1));
  const auto off = static_cast<std::ptrdiff_t>(L - 1);
  for (std::size_t i = 0; i < ext.size(); ++i) {
    ext[i] = x[symmetricIndex(static_cast<std::ptrdiff_t>(i) - off, n)];
  }
  cA.assign(outLen, 0.0);
  cD.assign(outLen, 0.0);
  const double* lo = w.decLo.data();
  const double* hi = w.decHi.data();
  for (std::size_t k = 0; k < outLen; ++k) {
    const double* base = ext.data() + (2 * k + 1) + (L - 1);  // points at x[2k+1]
    double a = 0.0;
    double d = 0.0;
    for (std::size_t j = 0; j < L; ++j) {
      const double v = *(base - static_cast<std::ptrdiff_t>(j));
      a += lo[j] * v;
      d += hi[j] * v;
    }
    cA[k] = a;
    cD[k] = d;
  }
}

std::vector<double> idwt(std::span<const double> cA, std::span<const double> cD, const Wavelet& w) {
  if (cA.size() != cD.size()) {
    throw std::invalid_argument("idwt: approximation and detail lengths differ");
  }
  // pywt upsampling_convolution_valid_sf: for i = L/2-1 .. N-1, o = 2 (i - L/2 + 1):
  // out[o] = sum_j f[2j] c[i-j], out[o+1] = sum_j f[2j+1] c[i-j].
  const std::size_t N = cA.size();
  const std::size_t L = w.length();
  const std::size_t half = L / 2;
  if (N + 1 < half) return {};
  std::vector<double> out(2 * N + 2 - L, 0.0);
  for (std::size_t i = half - 1, o = 0; i < N; ++i, o += 2) {
    double even = 0.0;
    double odd = 0.0;
    for (std::size_t j = 0; j < half; ++j) {
      even += w.recLo[2 * j] * cA[i - j] + w.recHi[2 * j] * cD[i - j];
      odd += w.recLo[2 * j + 1] * cA[i - j] + w.recHi[2 * j + 1] * cD[i - j];
    }
    out[o] = even;
    out[o + 1] = odd;
  }
  return out;
}

Decomposition wavedec(std::span<const double> x, const Wavelet& w, int level, LevelCheck check) {
  if (x.empty()) throw std::invalid_argument("wavedec: empty signal");
  if (level < 1) {
    throw std::invalid_argument("wavedec: level must be at least 1, got " + std::to_string(level));
  }
  const std::size_t L = w.length();
  if (check == LevelCheck::Strict && level > dwtMaxLevel(x.size(), L)) {
    const std::size_t need = minSamplesForLevel(level, L);
    throw InsufficientSamplesError(
        "wavelet " + w.name + " level " + std::to_string(level) + " needs at least " +
            std::to_string(need) + " samples ((L-1)*2^level with L=" + std::to_string(L) +
            "), got " + std::to_string(x.size()) +
            " (maximum level for this length: " + std::to_string(dwtMaxLevel(x.size(), L)) + ")",
        need, x.size());
  }
  Decomposition d;
  d.inputLength = x.size();
  d.coeffs.resize(static_cast<std::size_t>(level) + 1);
  std::vector<double> a(x.begin(), x.end());
  for (int j = 1; j <= level; ++j) {
    std::vector<double> cA;
    dwt(a, w, cA, d.detail(j));
    a = std::move(cA);
  }
  d.coeffs[0] = std::move(a);
  return d;
}

std::vector<double> waverec(const Decomposition& d, const Wavelet& w) {
  if (d.coeffs.empty()) return {};
  std::vector<double> a = d.coeffs[0];
  for (int j = d.level(); j >= 1; --j) {
    const auto& det = d.detail(j);
    if (a.size() == det.size() + 1) a.pop_back();  // pywt waverec: trim the odd extra
    if (a.size() != det.size()) {
      throw std::invalid_argument("waverec: coefficient lengths do not match at level " +
                                  std::to_string(j));
    }
    a = idwt(a, det, w);
  }
  if (a.size() > d.inputLength) a.resize(d.inputLength);  // cut to the input's length
  return a;
}

ThresholdRule thresholdRuleFromString(std::string_view s) {
  if (s == "rigrsure") return ThresholdRule::Rigrsure;
  if (s == "heursure") return ThresholdRule::Heursure;
  if (s == "sqtwolog") return ThresholdRule::Sqtwolog;
  if (s == "minimaxi") return ThresholdRule::Minimaxi;
  throw std::invalid_argument("unknown threshold rule '" + std::string(s) +
                              "' (rigrsure, heursure, sqtwolog, minimaxi)");
}

NoiseScaling noiseScalingFromString(std::string_view s) {
  if (s == "one") return NoiseScaling::One;
  if (s == "sln") return NoiseScaling::Sln;
  if (s == "mln") return NoiseScaling::Mln;
  throw std::invalid_argument("unknown noise scaling '" + std::string(s) + "' (one, sln, mln)");
}

std::string toString(ThresholdRule r) {
  switch (r) {
    case ThresholdRule::Rigrsure:
      return "rigrsure";
    case ThresholdRule::Heursure:
      return "heursure";
    case ThresholdRule::Sqtwolog:
      return "sqtwolog";
    case ThresholdRule::Minimaxi:
      return "minimaxi";
  }
  return "?";
}

std::string toString(NoiseScaling s) {
  switch (s) {
    case NoiseScaling::One:
      return "one";
    case NoiseScaling::Sln:
      return "sln";
    case NoiseScaling::Mln:
      return "mln";
  }
  return "?";
}

double thselectByCount(std::size_t n, ThresholdRule rule) {
  const auto dn = static_cast<double>(n);
  if (rule == ThresholdRule::Sqtwolog) return std::sqrt(2.0 * std::log(dn));
  if (rule == ThresholdRule::Minimaxi) return n <= 32 ? 0.0 : 0.3936 + 0.1829 * std::log2(dn);
  throw std::invalid_argument("thselectByCount: rule " + toString(rule) + " needs the data");
}

double thselect(std::span<const double> x, ThresholdRule rule) {
  if (x.empty()) return 0.0;
  switch (rule) {
    case ThresholdRule::Rigrsure:
      return rigrsure(x);
    case ThresholdRule::Heursure:
      return heursure(x);
    default:
      return thselectByCount(x.size(), rule);
  }
}

double noiseSigma(std::span<const double> d) {
  if (d.empty()) return 0.0;
  std::vector<double> a(d.size());
  std::transform(d.begin(), d.end(), a.begin(), [](double v) { return std::abs(v); });
  return median(std::move(a)) / 0.6745;
}

WdenResult wden(std::span<const double> x, const WdenOptions& opt) {
  return wden(x, waveletByName(opt.wavelet), opt);
}

WdenResult wden(std::span<const double> x, const Wavelet& w, const WdenOptions& opt) {
  Decomposition dec = wavedec(x, w, opt.level, opt.levelCheck);
  const int J = dec.level();
  WdenResult res;
  for (const auto& c : dec.coeffs) res.coefficientLengths.push_back(c.size());
  // Noise scale per level (algorithms.md 10.3).
  std::vector<double> s(static_cast<std::size_t>(J), 1.0);
  if (opt.scaling == NoiseScaling::Sln) {
    std::fill(s.begin(), s.end(), noiseSigma(dec.detail(1)));
  } else if (opt.scaling == NoiseScaling::Mln) {
    for (int j = 1; j <= J; ++j) s[static_cast<std::size_t>(j - 1)] = noiseSigma(dec.detail(j));
  }
  const bool byCount = opt.rule == ThresholdRule::Sqtwolog || opt.rule == ThresholdRule::Minimaxi;
  // wden: these two rules use the length of the whole coefficient vector.
  const double countThr = byCount ? thselectByCount(dec.totalLength(), opt.rule) : 0.0;
  const double tiny = std::sqrt(std::numeric_limits<double>::epsilon());
  for (int j = 1; j <= J; ++j) {
    auto& d = dec.detail(j);
    const double sj = s[static_cast<std::size_t>(j - 1)];
    double thr = countThr;
    if (!byCount) {
      // wden: a noise scale below sqrt(eps) * max(d) means "no noise": threshold 0
      // (also for a zero scale, where MATLAB would divide by zero).
      const double maxD = *std::max_element(d.begin(), d.end());
      if (!(sj > 0.0) || sj < tiny * maxD) {
        thr = 0.0;
      } else {
        std::vector<double> scaled(d.size());
        std::transform(d.begin(), d.end(), scaled.begin(), [sj](double v) { return v / sj; });
        thr = thselect(scaled, opt.rule);
      }
    }
    thr *= sj;
    res.thresholds.push_back(thr);
    threshold(d, thr, opt.soft);
  }
  res.signal = waverec(dec, w);
  return res;
}

}  // namespace footnav::analysis
