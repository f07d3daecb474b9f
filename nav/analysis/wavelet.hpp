// Discrete wavelet transform and MATLAB-style `wden` denoising (algorithms.md 10,
// tests/data/refvectors/README.md). Matches PyWavelets `wavedec`/`waverec` with
// mode='symmetric' (MATLAB's default dwtmode 'sym', half-sample symmetric extension).
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace footnav::analysis {

/// Too few samples for the requested decomposition level (or cluster size): the
/// message says how many samples are needed and how many there are.
class InsufficientSamplesError : public std::runtime_error {
 public:
  InsufficientSamplesError(const std::string& what, std::size_t needed, std::size_t have)
      : std::runtime_error(what), m_needed(needed), m_have(have) {}
  [[nodiscard]] std::size_t needed() const { return m_needed; }
  [[nodiscard]] std::size_t have() const { return m_have; }

 private:
  std::size_t m_needed;
  std::size_t m_have;
};

/// An orthogonal wavelet's four filters (algorithms.md 10.1):
/// Lo_R = scaling filter, Lo_D[k] = Lo_R[L-1-k], Hi_D[k] = (-1)^(k+1) Lo_R[k],
/// Hi_R[k] = Hi_D[L-1-k].
struct Wavelet {
  std::string name;
  std::vector<double> decLo, decHi, recLo, recHi;

  [[nodiscard]] std::size_t length() const { return recLo.size(); }
  [[nodiscard]] static Wavelet fromRecLo(std::string name, std::span<const double> recLo);
};

/// "db1".."db20", "sym2".."sym10"; throws std::invalid_argument for other names.
[[nodiscard]] Wavelet waveletByName(std::string_view name);
[[nodiscard]] std::vector<std::string> waveletNames();

/// Largest useful level, floor(log2(n / (L - 1))) (MATLAB wmaxlev, pywt dwt_max_level);
/// 0 when n < L - 1.
[[nodiscard]] int dwtMaxLevel(std::size_t n, std::size_t filterLength);
/// Samples needed for `level` to be within dwtMaxLevel: (L - 1) * 2^level.
[[nodiscard]] std::size_t minSamplesForLevel(int level, std::size_t filterLength);

/// Strict: a level above dwtMaxLevel throws InsufficientSamplesError. AllowAboveMax:
/// computes it anyway, as pywt (with a warning) and MATLAB do; the coarse coefficients
/// are then dominated by the boundary extension. Used to reproduce reference vectors.
enum class LevelCheck { Strict, AllowAboveMax };

/// Coefficients as pywt.wavedec returns them: [cA_J, cD_J, cD_{J-1}, ..., cD_1].
struct Decomposition {
  std::vector<std::vector<double>> coeffs;
  std::size_t inputLength = 0;
  [[nodiscard]] int level() const { return static_cast<int>(coeffs.size()) - 1; }
  /// Detail coefficients of level j (1 = finest).
  [[nodiscard]] std::vector<double>& detail(int j) { return coeffs[coeffs.size() - j]; }
  [[nodiscard]] const std::vector<double>& detail(int j) const { return coeffs[coeffs.size() - j]; }
  [[nodiscard]] std::size_t totalLength() const;
};

/// One level: output length floor((n + L - 1) / 2) each (algorithms.md 10.2).
void dwt(std::span<const double> x, const Wavelet& w, std::vector<double>& cA,
         std::vector<double>& cD);
/// Inverse of one level; returns 2 * len(cA) - L + 2 samples (pywt idwt). cA and cD
/// must have equal length.
[[nodiscard]] std::vector<double> idwt(std::span<const double> cA, std::span<const double> cD,
                                       const Wavelet& w);

/// Multilevel DWT. level >= 1; throws std::invalid_argument for level < 1 or empty x,
/// InsufficientSamplesError when level > dwtMaxLevel and check == Strict.
[[nodiscard]] Decomposition wavedec(std::span<const double> x, const Wavelet& w, int level,
                                    LevelCheck check = LevelCheck::Strict);
/// Multilevel inverse, cut to the decomposed input's length.
[[nodiscard]] std::vector<double> waverec(const Decomposition& d, const Wavelet& w);

enum class ThresholdRule { Rigrsure, Heursure, Sqtwolog, Minimaxi };
enum class NoiseScaling { One, Sln, Mln };

/// Parse "rigrsure"/"heursure"/"sqtwolog"/"minimaxi" and "one"/"sln"/"mln";
/// throw std::invalid_argument otherwise.
[[nodiscard]] ThresholdRule thresholdRuleFromString(std::string_view s);
[[nodiscard]] NoiseScaling noiseScalingFromString(std::string_view s);
[[nodiscard]] std::string toString(ThresholdRule r);
[[nodiscard]] std::string toString(NoiseScaling s);

/// MATLAB thselect on unit-noise data x (algorithms.md 10.4; refvectors/README.md).
[[nodiscard]] double thselect(std::span<const double> x, ThresholdRule rule);
/// Threshold depending only on the count n (sqtwolog, minimaxi).
[[nodiscard]] double thselectByCount(std::size_t n, ThresholdRule rule);
/// MATLAB wnoisest: median(|d|) / 0.6745 (no centring).
[[nodiscard]] double noiseSigma(std::span<const double> d);

struct WdenOptions {
  std::string wavelet = "db6";                   ///< seed paper section 3.3.1
  int level = 3;                                 ///< J (I-13: <= 3 walking, 4 static)
  ThresholdRule rule = ThresholdRule::Rigrsure;  ///< seed paper
  bool soft = true;                              ///< seed paper: soft thresholding
  NoiseScaling scaling = NoiseScaling::Mln;      ///< I-13 proposal (coloured noise)
  LevelCheck levelCheck = LevelCheck::Strict;
};

struct WdenResult {
  std::vector<double> signal;                   ///< denoised, same length as the input
  std::vector<double> thresholds;               ///< per level in data units, finest first
  std::vector<std::size_t> coefficientLengths;  ///< [len cA_J, len cD_J, ..., len cD_1]
};

/// MATLAB wden(x, rule, sorh, scal, J, wavelet) (algorithms.md 10.3-10.5).
[[nodiscard]] WdenResult wden(std::span<const double> x, const WdenOptions& opt);
/// Same with the wavelet already looked up (avoids the name lookup in loops).
[[nodiscard]] WdenResult wden(std::span<const double> x, const Wavelet& w, const WdenOptions& opt);

}  // namespace footnav::analysis
