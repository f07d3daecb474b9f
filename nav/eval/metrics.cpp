#include "nav/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace footnav::eval {
namespace {
/// Linear-interpolated percentile (the sorted-array definition) by selection:
/// the lo-th order statistic, then the smallest value above it. O(n); `v` is
/// reordered.
double percentile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto nth = v.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(v.begin(), nth, v.end());
  const double a = *nth;
  const double b = lo + 1 < v.size() ? *std::min_element(nth + 1, v.end()) : a;
  return a + (pos - static_cast<double>(lo)) * (b - a);
}

AxisError axisError(const std::vector<double>& e, const std::vector<double>& ref) {
  AxisError a;
  if (e.empty()) return a;
  a.min = *std::min_element(e.begin(), e.end());
  a.max = *std::max_element(e.begin(), e.end());
  double se = 0.0;
  double mean = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    se += e[i] * e[i];
    mean += ref[i];
  }
  mean /= static_cast<double>(ref.size());
  double sr = 0.0;
  for (double r : ref) sr += (r - mean) * (r - mean);
  a.rmse = std::sqrt(se / static_cast<double>(e.size()));
  a.residualRatePct = sr > 0.0 ? 100.0 * std::sqrt(se) / std::sqrt(sr) : 0.0;
  a.confidencePct = 100.0 - a.residualRatePct;
  return a;
}
}  // namespace

Vec3 interpolate(const std::vector<TruthPoint>& truth, double t) {
  std::size_t hint = 0;
  return interpolate(truth, t, hint);
}

Vec3 interpolate(const std::vector<TruthPoint>& truth, double t, std::size_t& hint) {
  if (truth.empty()) return Vec3::Zero();
  if (t <= truth.front().t) return truth.front().p;
  if (t >= truth.back().t) return truth.back().p;
  // The first point at or after t: a short walk forward from the hint when t
  // rose a little since the last call, else a binary search.
  auto it = truth.begin() + static_cast<std::ptrdiff_t>(std::min(hint, truth.size() - 1));
  const bool near = it == truth.begin() || (it - 1)->t < t;
  int steps = 0;
  if (near) {
    while (it != truth.end() && it->t < t && steps < 8) {
      ++it;
      ++steps;
    }
  }
  if (!near || (it != truth.end() && it->t < t)) {
    it = std::lower_bound(truth.begin(), truth.end(), t,
                          [](const TruthPoint& p, double x) { return p.t < x; });
  }
  hint = static_cast<std::size_t>(it - truth.begin());
  const TruthPoint& b = *it;
  const TruthPoint& a = *(it - 1);
  const double span = b.t - a.t;
  const double u = span > 0.0 ? (t - a.t) / span : 0.0;
  return a.p + u * (b.p - a.p);
}

double pathLength(const std::vector<TrackPoint>& track) {
  double d = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i)
    d += (track[i].p - track[i - 1].p).head<2>().norm();
  return d;
}

double pathLength(const std::vector<TruthPoint>& truth) {
  double d = 0.0;
  for (std::size_t i = 1; i < truth.size(); ++i)
    d += (truth[i].p - truth[i - 1].p).head<2>().norm();
  return d;
}

TrackErrors errorsAgainstTruth(const std::vector<TrackPoint>& track,
                               const std::vector<TruthPoint>& truth) {
  TrackErrors out;
  if (track.empty() || truth.empty()) return out;
  std::vector<double> ee, en, re, rn, radial;
  ee.reserve(track.size());
  en.reserve(track.size());
  re.reserve(track.size());
  rn.reserve(track.size());
  radial.reserve(track.size());
  const double t0 = truth.front().t;
  const double t1 = truth.back().t;
  double sum2 = 0.0;
  double sum = 0.0;
  Vec3 lastErr = Vec3::Zero();
  std::size_t hint = 0;  // track times rise: the search starts where the last ended
  for (const TrackPoint& tp : track) {
    if (tp.t < t0 - 1e-9 || tp.t > t1 + 1e-9) continue;
    const Vec3 ref = interpolate(truth, tp.t, hint);
    const Vec3 e = tp.p - ref;
    ee.push_back(e.x());
    en.push_back(e.y());
    re.push_back(ref.x());
    rn.push_back(ref.y());
    const double r = e.head<2>().norm();
    radial.push_back(r);
    sum2 += r * r;
    sum += r;
    out.max2d = std::max(out.max2d, r);
    lastErr = e;
  }
  out.n = radial.size();
  if (out.n == 0) return out;
  out.east = axisError(ee, re);
  out.north = axisError(en, rn);
  out.rmse2d = std::sqrt(sum2 / static_cast<double>(out.n));
  out.mean2d = sum / static_cast<double>(out.n);
  out.final = lastErr.head<2>().norm();
  out.distance = pathLength(truth);
  out.finalPctDistance = out.distance > 0.0 ? 100.0 * out.final / out.distance : 0.0;
  out.cep50 = percentile(radial, 0.5);  // reorders radial: its sums are taken
  out.cep95 = percentile(radial, 0.95);
  return out;
}

CheckpointErrors errorsAgainstCheckpoints(const std::vector<TrackPoint>& track,
                                          const std::vector<Checkpoint>& cps) {
  CheckpointErrors out;
  if (track.empty() || cps.empty()) return out;
  out.distance = pathLength(track);
  const Eigen::Vector2d end = track.back().p.head<2>();
  out.final = (end - Eigen::Vector2d(cps.back().x, cps.back().y)).norm();
  out.finalPctDistance = out.distance > 0.0 ? 100.0 * out.final / out.distance : 0.0;
  for (const Checkpoint& c : cps) {
    double best = std::numeric_limits<double>::infinity();
    const Eigen::Vector2d cp(c.x, c.y);
    for (const TrackPoint& tp : track) best = std::min(best, (tp.p.head<2>() - cp).norm());
    out.nearest.push_back(best);
  }
  return out;
}

double headingAlignment(const std::vector<TrackPoint>& track, const std::vector<TruthPoint>& truth,
                        double metres) {
  if (track.empty() || truth.empty()) return 0.0;
  const Vec3 t0 = truth.front().p;
  Eigen::Vector2d dTruth = Eigen::Vector2d::Zero();
  for (const TruthPoint& p : truth) {
    if ((p.p - t0).head<2>().norm() >= metres) {
      dTruth = (p.p - t0).head<2>();
      break;
    }
  }
  const Vec3 s0 = track.front().p;
  Eigen::Vector2d dTrack = Eigen::Vector2d::Zero();
  for (const TrackPoint& p : track) {
    if ((p.p - s0).head<2>().norm() >= metres) {
      dTrack = (p.p - s0).head<2>();
      break;
    }
  }
  if (dTruth.isZero() || dTrack.isZero()) return 0.0;
  return std::atan2(dTruth.y(), dTruth.x()) - std::atan2(dTrack.y(), dTrack.x());
}

void rotateTrack(std::vector<TrackPoint>& track, const Vec3& centre, double angle) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  for (TrackPoint& p : track) p.p = centre + r * (p.p - centre);
}

RigidFit rigidAlignment(const std::vector<TrackPoint>& track,
                        const std::vector<TruthPoint>& truth) {
  RigidFit fit;
  if (track.empty() || truth.size() < 2) return fit;
  // Matched pairs (track sample, truth interpolated at its time), inside
  // the truth's span.
  std::size_t hint = 0;
  Eigen::Vector2d ma = Eigen::Vector2d::Zero();
  Eigen::Vector2d mb = Eigen::Vector2d::Zero();
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> pairs;
  pairs.reserve(track.size());
  for (const TrackPoint& p : track) {
    if (p.t < truth.front().t || p.t > truth.back().t) continue;
    const Eigen::Vector2d a = p.p.head<2>();
    const Eigen::Vector2d b = interpolate(truth, p.t, hint).head<2>();
    pairs.emplace_back(a, b);
    ma += a;
    mb += b;
  }
  if (pairs.size() < 2) return fit;
  ma /= static_cast<double>(pairs.size());
  mb /= static_cast<double>(pairs.size());
  double sxx = 0.0;  // sum of dot and cross products of the centred pairs
  double sxy = 0.0;
  for (const auto& [a, b] : pairs) {
    const Eigen::Vector2d da = a - ma;
    const Eigen::Vector2d db = b - mb;
    sxx += da.dot(db);
    sxy += da.x() * db.y() - da.y() * db.x();
  }
  fit.angle = std::atan2(sxy, sxx);
  const Eigen::Rotation2Dd r(fit.angle);
  const Eigen::Vector2d t = mb - r * ma;
  fit.translation = Vec3(t.x(), t.y(), 0.0);
  return fit;
}

void applyRigid(std::vector<TrackPoint>& track, const RigidFit& fit) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(fit.angle, Vec3::UnitZ()).toRotationMatrix();
  for (TrackPoint& p : track) p.p = r * p.p + fit.translation;
}

}  // namespace footnav::eval
