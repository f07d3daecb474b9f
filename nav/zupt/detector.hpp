// Zero-velocity detection (algorithms.md 4): the seed paper's multi-condition
// detector (eqs. 6-9: C1 |a| band, C2 windowed variance of |a|, C3 |w|,
// combined with AND) and SHOE/GLRT (Skog et al. 2010), followed by a median
// filter of the decision and removal of too-short stance runs.
//
// Streaming with a fixed look-ahead: the decision for sample k is final once
// sample k + latency() has arrived (or at finish()). Offline and live use the
// same code, so they give the same decisions.
#pragma once

#include "nav/config.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace footnav {

/// The median (the upper one for an even count) of at most five recent
/// counts: the detector's stride period, the pipeline's stance length.
[[nodiscard]] std::size_t medianOfRecent(const std::deque<std::size_t>& recent);

class ZuptDetector {
 public:
  ZuptDetector(const DetectorConfig& cfg, double gravity, double rateHz);

  void push(const ImuSample& s);
  /// No more samples: the remaining decisions use truncated windows.
  void finish();
  /// Takes the next final decision (in sample order); false when none is ready.
  bool pop(DetectorStats& out);

  [[nodiscard]] std::size_t latency() const { return m_half + m_medianHalf + (m_minRun - 1); }
  [[nodiscard]] std::size_t varianceHalfWindow() const { return m_varHalf; }
  [[nodiscard]] std::size_t shoeHalfWindow() const { return m_shoeHalf; }
  [[nodiscard]] std::size_t medianHalfWindow() const { return m_medianHalf; }
  [[nodiscard]] std::size_t minRun() const { return m_minRun; }
  /// Times the stance watchdog raised the threshold (DetectorConfig::watchdog).
  [[nodiscard]] std::size_t watchdogActions() const { return m_watchdogActions; }
  /// Longest run of final decisions without stance after the first stance, s.
  [[nodiscard]] double longestNoStanceSeconds() const {
    return static_cast<double>(m_longestNoStance) / m_rateHz;
  }

 private:
  struct Input {
    Vec3 acc;
    Vec3 gyr;
    double accNorm;
  };
  void advance();
  void computeRaw(std::size_t k);
  /// Sample variance of |f| over the centred window of half-width `half`
  /// around input k (truncated at the ends).
  [[nodiscard]] double accNormVariance(std::size_t k, std::size_t half) const;
  void computeMedian(std::size_t k);
  void computeFinal(std::size_t k);
  [[nodiscard]] const Input& in(std::size_t k) const { return m_in[k - m_inBase]; }
  [[nodiscard]] bool med(std::size_t k) const { return m_med[k - m_medBase] != 0; }

  /// tau for sample k from the quiet level and the watchdog boost.
  [[nodiscard]] double threshold(double stat, double gyroNorm);
  void watch(std::size_t k, bool stance);

  DetectorConfig m_cfg;
  double m_gravity;
  double m_rateHz;
  // Adaptation: a running mean of s over the quiet window, and the minimum of
  // that mean over the adaptation window (a monotonic deque), plus the peak
  // |w| over the same window (is the foot walking?).
  std::size_t m_quietN = 1;
  std::size_t m_adaptN = 1;
  std::deque<double> m_quietRing;
  double m_quietSum = 0.0;
  std::deque<std::pair<std::size_t, double>> m_minQ;
  std::deque<std::pair<std::size_t, double>> m_maxW;
  std::size_t m_rawCount = 0;
  // Watchdog (on final decisions).
  double m_boost = 1.0;
  bool m_prevStance = false;
  bool m_seenStance = false;
  std::size_t m_lastStanceEnd = 0;  ///< sample after the last stance sample
  std::size_t m_lastStanceStart = 0;
  std::size_t m_nextBoostAt = 0;
  std::deque<std::size_t> m_periods;  ///< recent stance-start to stance-start, samples
  std::size_t m_period;               ///< their median (1.2 s until there are any)
  std::size_t m_watchdogActions = 0;
  std::size_t m_longestNoStance = 0;
  bool m_boostedNow = false;
  // Short-stance mode (DetectorConfig::watchdogShortStance): on after a
  // second watchdog action without stance or within four strides of the
  // last, off once the full windows hold three stances in a row.
  bool m_short = false;
  std::size_t m_fullRun = 0;
  std::size_t m_actionsSinceStance = 0;
  std::size_t m_lastActionAt = 0;
  std::size_t m_fullStances = 0;
  std::size_t m_shortHalf = 0;
  std::size_t m_shortMinRun = 1;
  std::size_t m_varHalf;
  std::size_t m_shoeHalf;
  std::size_t m_half;
  std::size_t m_medianHalf;
  std::size_t m_minRun;
  bool m_finished = false;

  std::deque<Input> m_in;
  std::size_t m_inBase = 0;
  std::size_t m_inCount = 0;
  std::deque<DetectorStats> m_raw;  // stats of samples [m_rawBase, m_rawNext)
  std::size_t m_rawBase = 0;
  std::size_t m_rawNext = 0;
  std::deque<std::uint8_t> m_med;  // median-filtered decisions [m_medBase, m_medNext)
  std::size_t m_medBase = 0;
  std::size_t m_medNext = 0;
  std::size_t m_finalNext = 0;
  std::deque<DetectorStats> m_out;
};

}  // namespace footnav
