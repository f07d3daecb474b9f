#include "app/reference.hpp"

#include "nav/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footnav::app {

std::optional<Vec3> TruthInterpolator::at(double t) {
  const auto& tr = *m_truth;
  if (m_period > 0 && !tr.empty() && t > tr.back().t) {
    t = tr.front().t + std::fmod(t - tr.front().t, m_period);
    if (t > tr.back().t) return tr.back().p;  // between the last truth row and the next pass
  }
  if (tr.empty() || t < tr.front().t || t > tr.back().t) return std::nullopt;
  return eval::interpolate(tr, t, m_index);  // walks on from the last call's place
}

std::optional<ErrorRec> errorAt(const EpochRec& e, TruthInterpolator& truth) {
  const auto ref = truth.at(e.t);
  if (!ref) return std::nullopt;
  ErrorRec r;
  r.t = e.t;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    r.en[i][0] = static_cast<float>(e.est[i].p[0] - ref->x());
    r.en[i][1] = static_cast<float>(e.est[i].p[1] - ref->y());
  }
  return r;
}

double truthLength(const std::vector<TruthPoint>& truth) {
  double d = 0.0;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    d += std::hypot(truth[k].p.x() - truth[k - 1].p.x(), truth[k].p.y() - truth[k - 1].p.y());
  }
  return d;
}

namespace {

struct AxisAccumulator {
  double n = 0, sumE2 = 0, sumRef = 0, sumRef2 = 0;
  double minE = std::numeric_limits<double>::infinity();
  double maxE = -std::numeric_limits<double>::infinity();
  void add(double e, double ref) {
    n += 1;
    sumE2 += e * e;
    sumRef += ref;
    sumRef2 += ref * ref;
    minE = std::min(minE, e);
    maxE = std::max(maxE, e);
  }
  [[nodiscard]] AxisMetrics result() const {
    AxisMetrics m;
    if (n == 0) return m;
    m.minM = minE;
    m.maxM = maxE;
    m.rmseM = std::sqrt(sumE2 / n);
    // NRMSE of algorithms.md 11.1 [I-15]: sqrt(sum e^2) / sqrt(sum (p - mean)^2).
    const double spread = sumRef2 - sumRef * sumRef / n;
    m.residualPct = spread > 0 ? 100.0 * std::sqrt(sumE2) / std::sqrt(spread) : 0.0;
    m.confidencePct = 100.0 - m.residualPct;
    return m;
  }
};

double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const auto k =
      static_cast<std::size_t>(std::clamp(q * double(v.size() - 1), 0.0, double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double horizontalDistance(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  return std::hypot(double(a[0]) - b[0], double(a[1]) - b[1]);
}

void summarizeTrack(const Run& run, std::size_t n, std::size_t i, EstimatorMetrics& m) {
  double d = 0.0;
  for (std::size_t k = 1; k < n; ++k)
    d += horizontalDistance(run.epochs[k].est[i].p, run.epochs[k - 1].est[i].p);
  m.distanceM = d;
}

void summarizeTruth(const Walk& walk, const Run& run, std::size_t i, EstimatorMetrics& m) {
  const std::size_t ne = run.errors.size();
  if (ne == 0) return;
  AxisAccumulator east, north;
  std::vector<double> radial;
  radial.reserve(ne);
  TruthInterpolator truth(&walk.truth, walk.truthPeriod);
  double sumR2 = 0.0;
  for (std::size_t k = 0; k < ne; ++k) {
    const ErrorRec& r = run.errors[k];
    const auto ref = truth.at(r.t);
    const double ex = r.en[i][0];
    const double ey = r.en[i][1];
    east.add(ex, ref ? ref->x() : 0.0);
    north.add(ey, ref ? ref->y() : 0.0);
    const double rr = std::hypot(ex, ey);
    radial.push_back(rr);
    sumR2 += rr * rr;
    m.max2dM = std::max(m.max2dM, rr);
  }
  m.east = east.result();
  m.north = north.result();
  m.rmse2dM = std::sqrt(sumR2 / double(ne));
  m.finalM = radial.back();
  const double length = truthLength(walk.truth);
  m.finalPctDistance = length > 0 ? 100.0 * m.finalM / length : 0.0;
  m.cep50M = percentile(radial, 0.50);
  m.cep95M = percentile(radial, 0.95);
  m.valid = true;
}

void summarizeCheckpoints(const Walk& walk, const Run& run, std::size_t n, std::size_t i,
                          EstimatorMetrics& m) {
  const auto& cps = walk.checkpoints;
  m.checkpointDistM.assign(cps.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = run.epochs[k].est[i].p;
    for (std::size_t c = 0; c < cps.size(); ++c) {
      const double d = std::hypot(p[0] - cps[c].x, p[1] - cps[c].y);
      m.checkpointDistM[c] = std::min(m.checkpointDistM[c], d);
    }
  }
  if (!m.valid && n > 0 && !cps.empty()) {
    const auto& p = run.epochs[n - 1].est[i].p;
    m.finalM = std::hypot(p[0] - cps.back().x, p[1] - cps.back().y);
    m.finalPctDistance = m.distanceM > 0 ? 100.0 * m.finalM / m.distanceM : 0.0;
    m.valid = true;
  }
}

}  // namespace

RunSummary summarize(const Walk& walk, const Run& run, bool aligned) {
  RunSummary s;
  const std::size_t n = run.epochs.size();
  const bool haveTruth = !walk.truth.empty();
  s.reference = haveTruth ? QStringLiteral("truth")
                          : (walk.checkpoints.empty() ? QString() : QStringLiteral("checkpoints"));
  if (aligned) s.aligned = QStringLiteral("heading@1m");
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    EstimatorMetrics& m = s.est[i];
    summarizeTrack(run, n, i, m);
    if (haveTruth) summarizeTruth(walk, run, i, m);
    if (!walk.checkpoints.empty()) summarizeCheckpoints(walk, run, n, i, m);
  }
  return s;
}

}  // namespace footnav::app
