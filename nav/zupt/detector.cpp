#include "nav/zupt/detector.hpp"

#include <algorithm>
#include <cmath>

namespace footnav {
namespace {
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
      m_varHalf(halfWindow(cfg.varianceWindow, rateHz, 1)),
      m_shoeHalf(halfWindow(cfg.shoeWindow, rateHz, 0)),
      // The variance is plotted for both detectors: look ahead far enough for it.
      m_half(std::max(m_varHalf, m_shoeHalf)),
      m_medianHalf(halfWindow(cfg.medianWindow, rateHz, 0)),
      m_minRun(std::max<std::size_t>(
          1, static_cast<std::size_t>(std::lround(cfg.minStance * rateHz)))) {}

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

void ZuptDetector::computeRaw(std::size_t k) {
  DetectorStats st;
  const Input& x = in(k);
  st.accNorm = static_cast<float>(x.accNorm);
  st.gyroNorm = static_cast<float>(x.gyr.norm());

  // Eq. 9 [I-5]: centred window of n = 2s+1 samples on |f|, 1/(n-1) (truncated at the ends).
  const std::size_t lo = k >= m_varHalf ? k - m_varHalf : 0;
  const std::size_t hi = std::min(m_inCount - 1, k + m_varHalf);
  double mean = 0.0;
  for (std::size_t j = lo; j <= hi; ++j) mean += in(j).accNorm;
  const double n = static_cast<double>(hi - lo + 1);
  mean /= n;
  double var = 0.0;
  for (std::size_t j = lo; j <= hi; ++j) {
    const double d = in(j).accNorm - mean;
    var += d * d;
  }
  var = n > 1.0 ? var / (n - 1.0) : 0.0;
  st.accVar = static_cast<float>(var);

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
  st.raw = m_cfg.type == DetectorType::Shoe ? (t / w < m_cfg.shoeGamma)
                                            : (st.c1 && st.c2 && st.c3);  // AND
  m_raw.push_back(st);
}

void ZuptDetector::computeMedian(std::size_t k) {
  // Median of a binary sequence = majority vote over the (truncated) window.
  const std::size_t lo = std::max(k >= m_medianHalf ? k - m_medianHalf : 0, m_rawBase);
  const std::size_t hi = std::min(m_rawNext - 1, k + m_medianHalf);
  std::size_t votes = 0;
  for (std::size_t j = lo; j <= hi; ++j) votes += m_raw[j - m_rawBase].raw ? 1 : 0;
  m_med.push_back(2 * votes > (hi - lo + 1) ? 1 : 0);
}

void ZuptDetector::computeFinal(std::size_t k) {
  DetectorStats st = m_raw[k - m_rawBase];
  bool stance = med(k);
  if (stance && m_minRun > 1) {
    std::size_t run = 1;
    for (std::size_t j = k; j > m_medBase && run < m_minRun && med(j - 1); --j) ++run;
    for (std::size_t j = k + 1; j < m_medNext && run < m_minRun && med(j); ++j) ++run;
    stance = run >= m_minRun;
  }
  st.stance = stance;
  m_out.push_back(st);
}

}  // namespace footnav
