#include "nav/zupt/detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace footnav {
namespace {
/// Two watchdog actions this many stride periods apart (or closer) are a gait
/// whose stances the full windows keep missing, not one odd stride.
constexpr std::size_t kShortWithinStrides = 4;
/// Stances the full windows hold, in a row, that end the short-stance mode.
constexpr std::size_t kFullStancesToLeave = 3;
/// Half-width of a centred window of `seconds` (at least `minHalf`).
std::size_t halfWindow(double seconds, double rateHz, std::size_t minHalf) {
  const double n = seconds * rateHz;
  const auto half = static_cast<long>(std::lround((n - 1.0) / 2.0));
  return std::max<std::size_t>(minHalf, static_cast<std::size_t>(std::max(0L, half)));
}
}  // namespace

ZuptDetector::ZuptDetector(const DetectorConfig& cfg, double gravity, double rateHz)
    : m_cfg(cfg),
      m_gravity(gravity),
      m_rateHz(rateHz > 0.0 ? rateHz : 100.0),
      m_quietN(std::max<std::size_t>(
          1, static_cast<std::size_t>(std::lround(cfg.adaptQuietSeconds * m_rateHz)))),
      m_adaptN(std::max<std::size_t>(
          2, static_cast<std::size_t>(std::lround(cfg.adaptWindow * m_rateHz)))),
      m_period(static_cast<std::size_t>(std::lround(1.2 * m_rateHz))),
      m_varHalf(halfWindow(cfg.varianceWindow, rateHz, 1)),
      m_shoeHalf(halfWindow(cfg.shoeWindow, rateHz, 0)),
      // The variance is plotted for both detectors: look ahead far enough for it.
      m_half(std::max(m_varHalf, m_shoeHalf)),
      m_medianHalf(halfWindow(cfg.medianWindow, rateHz, 0)),
      m_minRun(
          std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(cfg.minStance * rateHz)))) {
  const double shortS = std::max(0.0, cfg.watchdogShortStance);
  m_shortHalf = std::min(
      m_varHalf, static_cast<std::size_t>(std::max(1L, std::lround(shortS / 3.0 * m_rateHz))));
  m_shortMinRun = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(shortS * m_rateHz)),
                                          1, m_minRun);
}

void ZuptDetector::push(const ImuSample& s) {
  m_in.push_back(Input{s.acc, s.gyr, s.acc.norm()});
  ++m_inCount;
  advance();
}

void ZuptDetector::finish() {
  m_finished = true;
  advance();
}

bool ZuptDetector::pop(DetectorStats& out) {
  if (m_out.empty()) return false;
  out = m_out.front();
  m_out.pop_front();
  return true;
}

void ZuptDetector::advance() {
  while (m_rawNext < m_inCount && (m_finished || m_rawNext + m_half < m_inCount)) {
    computeRaw(m_rawNext++);
  }
  while (m_medNext < m_rawNext && (m_finished || m_medNext + m_medianHalf < m_rawNext)) {
    computeMedian(m_medNext++);
  }
  while (m_finalNext < m_medNext && (m_finished || m_finalNext + m_minRun - 1 < m_medNext)) {
    computeFinal(m_finalNext++);
  }
  // Drop what no window can reach any more.
  const std::size_t keepIn = m_rawNext > m_half ? m_rawNext - m_half : 0;
  while (m_inBase < keepIn && !m_in.empty()) {
    m_in.pop_front();
    ++m_inBase;
  }
  const std::size_t keepRaw =
      std::min(m_finalNext, m_medNext > m_medianHalf ? m_medNext - m_medianHalf : 0);
  while (m_rawBase < keepRaw && !m_raw.empty()) {
    m_raw.pop_front();
    ++m_rawBase;
  }
  const std::size_t keepMed = m_finalNext >= m_minRun ? m_finalNext - m_minRun + 1 : 0;
  while (m_medBase < keepMed && !m_med.empty()) {
    m_med.pop_front();
    ++m_medBase;
  }
}

double ZuptDetector::accNormVariance(std::size_t k, std::size_t half) const {
  const std::size_t lo = k >= half ? k - half : 0;
  const std::size_t hi = std::min(m_inCount - 1, k + half);
  double mean = 0.0;
  for (std::size_t j = lo; j <= hi; ++j) mean += in(j).accNorm;
  const double n = static_cast<double>(hi - lo + 1);
  mean /= n;
  double var = 0.0;
  for (std::size_t j = lo; j <= hi; ++j) {
    const double d = in(j).accNorm - mean;
    var += d * d;
  }
  return n > 1.0 ? var / (n - 1.0) : 0.0;
}

void ZuptDetector::computeRaw(std::size_t k) {
  DetectorStats st;
  const Input& x = in(k);
  st.accNorm = static_cast<float>(x.accNorm);
  st.gyroNorm = static_cast<float>(x.gyr.norm());

  // Eq. 9 [I-5]: centred window of n = 2s+1 samples on |f|, 1/(n-1) (truncated at the ends).
  const double var = accNormVariance(k, m_varHalf);
  st.accVar = static_cast<float>(var);
  // In short-stance mode the variance is also taken over a short centred
  // window: a running foot is flat for ~70 ms, less than the full window,
  // which then always spans a heel strike or a toe-off.
  const double varShort = m_short ? std::min(var, accNormVariance(k, m_shortHalf)) : var;

  // SHOE (4.2): centred window of W = 2h+1 samples.
  const std::size_t slo = k >= m_shoeHalf ? k - m_shoeHalf : 0;
  const std::size_t shi = std::min(m_inCount - 1, k + m_shoeHalf);
  Vec3 meanAcc = Vec3::Zero();
  for (std::size_t j = slo; j <= shi; ++j) meanAcc += in(j).acc;
  const double w = static_cast<double>(shi - slo + 1);
  meanAcc /= w;
  const Vec3 gdir = meanAcc.norm() > 0.0 ? Vec3(meanAcc.normalized() * m_gravity) : Vec3::Zero();
  const double ia = 1.0 / (m_cfg.shoeSigmaAcc * m_cfg.shoeSigmaAcc);
  const double ig = 1.0 / (m_cfg.shoeSigmaGyro * m_cfg.shoeSigmaGyro);
  double t = 0.0;
  for (std::size_t j = slo; j <= shi; ++j) {
    t += ia * (in(j).acc - gdir).squaredNorm() + ig * in(j).gyr.squaredNorm();
  }
  st.shoe = static_cast<float>(t / w);

  st.c1 = x.accNorm > m_cfg.accMin && x.accNorm < m_cfg.accMax;  // eq. 6
  st.c2 = var < m_cfg.accVarMax;                                 // eq. 7
  st.c3 = st.gyroNorm < m_cfg.gyroMax;                           // eq. 8
  // Each condition as a ratio (< 1: it holds), s the largest: s < 1 is
  // exactly the AND of eqs. 6-8 (or SHOE's T < gamma).
  double stat = 0.0;
  double statFull = 0.0;
  if (m_cfg.type == DetectorType::Shoe) {
    stat = statFull = std::sqrt(std::max(0.0, t / w) / m_cfg.shoeGamma);
  } else {
    const double mid = 0.5 * (m_cfg.accMin + m_cfg.accMax);
    const double half = std::max(1e-9, 0.5 * (m_cfg.accMax - m_cfg.accMin));
    const double accR = std::abs(x.accNorm - mid) / half;
    const double gyrR = static_cast<double>(st.gyroNorm) / m_cfg.gyroMax;
    statFull = std::max({accR, var / m_cfg.accVarMax, gyrR});
    stat = m_short ? std::max({accR, varShort / m_cfg.accVarMax, gyrR}) : statFull;
  }
  const double tau = threshold(stat, st.gyroNorm);
  // Three stances in a row that the full windows hold: the gait has
  // ordinary stances again (a watchdog action starts the count afresh).
  if (m_short) {
    m_fullRun = statFull < tau ? m_fullRun + 1 : 0;
    if (m_fullRun == m_minRun && ++m_fullStances >= kFullStancesToLeave) {
      m_short = false;
      m_fullStances = 0;
    }
  }
  st.stat = static_cast<float>(stat);
  st.threshold = static_cast<float>(tau);
  st.watchdog = m_boostedNow;
  m_boostedNow = false;
  st.raw = stat < tau;
  m_raw.push_back(st);
}

double ZuptDetector::threshold(double stat, double gyroNorm) {
  const std::size_t k = m_rawCount++;
  if (!m_cfg.adaptive && !m_cfg.watchdog) return 1.0;
  // The quiet level: the smallest mean of s over quietN samples within the
  // last adaptN (causal; the stance of the current stride counts once it
  // has been seen).
  m_quietRing.push_back(stat);
  m_quietSum += stat;
  if (m_quietRing.size() > m_quietN) {
    m_quietSum -= m_quietRing.front();
    m_quietRing.pop_front();
  }
  const double mean = m_quietSum / static_cast<double>(m_quietRing.size());
  while (!m_minQ.empty() && m_minQ.back().second >= mean) m_minQ.pop_back();
  m_minQ.emplace_back(k, mean);
  while (m_minQ.front().first + m_adaptN <= k) m_minQ.pop_front();
  while (!m_maxW.empty() && m_maxW.back().second <= gyroNorm) m_maxW.pop_back();
  m_maxW.emplace_back(k, gyroNorm);
  while (m_maxW.front().first + m_adaptN <= k) m_maxW.pop_front();
  double tau = 1.0;
  if (m_cfg.adaptive && k + 1 >= m_adaptN) {
    tau = std::clamp(m_cfg.adaptGain * m_minQ.front().second, 1.0, std::max(1.0, m_cfg.adaptMax));
  }
  if (m_cfg.watchdog) tau = std::min(tau * m_boost, std::max(tau, m_cfg.watchdogMax));
  return tau;
}

std::size_t medianOfRecent(const std::deque<std::size_t>& recent) {
  std::array<std::size_t, 5> p{};
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::size_t>(recent.size(), p.size()));
  if (n == 0) return 0;
  std::copy(recent.end() - n, recent.end(), p.begin());
  std::nth_element(p.begin(), p.begin() + n / 2, p.begin() + n);
  return p[static_cast<std::size_t>(n / 2)];
}

void ZuptDetector::watch(std::size_t k, bool stance) {
  if (stance && !m_prevStance) {  // a stance begins
    if (m_seenStance) {
      m_periods.push_back(k - m_lastStanceStart);
      if (m_periods.size() > 5) m_periods.pop_front();
      m_longestNoStance = std::max(m_longestNoStance, k - m_lastStanceEnd);
      m_period = medianOfRecent(m_periods);  // the stride period
    }
    m_lastStanceStart = k;
    m_seenStance = true;
    m_actionsSinceStance = 0;
    // Stances are back: the boost relaxes, a step per stance.
    m_boost = std::max(1.0, m_boost / std::sqrt(m_cfg.watchdogBoost));
  }
  if (stance) m_lastStanceEnd = k + 1;
  m_prevStance = stance;
  // Also before the first stance: a walk that starts moving unseen.
  if (!m_cfg.watchdog || stance) return;
  const std::size_t period = m_period;
  const auto late = static_cast<std::size_t>(m_cfg.watchdogStrides * static_cast<double>(period));
  const bool walking = !m_maxW.empty() && m_maxW.front().second > m_cfg.gaitGyro;
  if (!walking || k < m_lastStanceEnd + late || k < m_nextBoostAt) return;
  if (m_boost * m_cfg.watchdogBoost > m_cfg.watchdogMax + 1e-9) return;
  // A second action with no stance between: the flat is shorter than the
  // windows can see, not only quieter than the thresholds.
  const bool again = m_watchdogActions > 0 && k < m_lastActionAt + kShortWithinStrides * period;
  if ((++m_actionsSinceStance >= 2 || again) && m_cfg.watchdogShortStance > 0.0 &&
      m_cfg.type == DetectorType::MultiCondition) {
    m_short = true;
  }
  m_lastActionAt = k;
  m_fullStances = 0;
  m_boost *= m_cfg.watchdogBoost;
  ++m_watchdogActions;
  m_boostedNow = true;
  m_nextBoostAt = k + period / 2;
}

void ZuptDetector::computeMedian(std::size_t k) {
  // Median of a binary sequence = majority vote over the (truncated) window.
  const std::size_t mh = m_short ? std::min(m_medianHalf, m_shortHalf) : m_medianHalf;
  const std::size_t lo = std::max(k >= mh ? k - mh : 0, m_rawBase);
  const std::size_t hi = std::min(m_rawNext - 1, k + mh);
  std::size_t votes = 0;
  for (std::size_t j = lo; j <= hi; ++j) votes += m_raw[j - m_rawBase].raw ? 1 : 0;
  m_med.push_back(2 * votes > (hi - lo + 1) ? 1 : 0);
}

void ZuptDetector::computeFinal(std::size_t k) {
  DetectorStats st = m_raw[k - m_rawBase];
  bool stance = med(k);
  const std::size_t minRun = m_short ? m_shortMinRun : m_minRun;
  if (stance && minRun > 1) {
    std::size_t run = 1;
    for (std::size_t j = k; j > m_medBase && run < minRun && med(j - 1); --j) ++run;
    for (std::size_t j = k + 1; j < m_medNext && run < minRun && med(j); ++j) ++run;
    stance = run >= minRun;
  }
  st.stance = stance;
  watch(k, stance);
  m_out.push_back(st);
}

}  // namespace footnav
