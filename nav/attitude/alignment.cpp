#include "nav/attitude/alignment.hpp"

#include "nav/attitude/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace footnav {

std::size_t quietPrefix(const std::vector<ImuSample>& samples, const AlignmentConfig& cfg) {
  const std::size_t n = samples.size();
  if (n < 8 || cfg.quietSigma <= 0.0) return n;
  const double span = samples.back().t - samples.front().t;
  const double rate = span > 0.0 ? static_cast<double>(n - 1) / span : 100.0;
  // Reference: the first minSeconds (at least a quarter of the window): its
  // per-axis median and the RMS deviation from it (not the MAD, which a
  // quantised gyro makes zero).
  const auto ref = std::clamp<std::size_t>(
      static_cast<std::size_t>(std::lround(std::max(cfg.minSeconds * rate, 0.25 * n))), 4, n);
  Vec3 med = Vec3::Zero();
  double spread = 0.0;
  std::vector<double> col(ref);
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t i = 0; i < ref; ++i) col[i] = samples[i].gyr[axis];
    std::nth_element(col.begin(), col.begin() + static_cast<std::ptrdiff_t>(ref / 2), col.end());
    med[axis] = col[ref / 2];
    double ss = 0.0;
    for (std::size_t i = 0; i < ref; ++i) ss += std::pow(samples[i].gyr[axis] - med[axis], 2);
    spread = std::max(spread, std::sqrt(ss / static_cast<double>(ref)));
  }
  // The foot starts to move where a short mean (~25 ms) of |w - median|
  // leaves the noise: quietSigma spreads, and never less than quietFloor.
  const double limit = std::max(cfg.quietSigma * spread, cfg.quietFloor);
  const auto win = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.025 * rate)));
  const auto guard = static_cast<std::size_t>(std::lround(cfg.quietGuardSeconds * rate));
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += (samples[i].gyr - med).norm();
    if (i >= win) sum -= (samples[i - win].gyr - med).norm();
    if (i + 1 < win || i < ref) continue;
    if (sum / static_cast<double>(win) > limit) {
      const std::size_t onset = i + 1 > win + guard ? i + 1 - win - guard : 0;
      return std::max(onset, ref);
    }
  }
  return n;
}

Alignment alignStill(const std::vector<ImuSample>& samples, const AlignmentConfig& cfg,
                     std::optional<double> headingDeg) {
  Alignment a;
  // Only the quiet part: a still start often ends with the first, slow
  // motion of the foot, which the stance detector still calls still and
  // which would otherwise enter the gyro bias (docs/decisions.md).
  const std::vector<ImuSample> quiet(
      samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(quietPrefix(samples, cfg)));
  Vec3 f = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  Vec3 m = Vec3::Zero();
  std::size_t nMag = 0;
  for (const ImuSample& s : quiet) {
    f += s.acc;
    w += s.gyr;
    if (s.hasMag()) {
      m += s.mag;
      ++nMag;
    }
  }
  const double n = static_cast<double>(quiet.size());
  f /= n;
  w /= n;
  // Tilt: the rotation that maps measured "up" in b onto n's up (1.3 step 2),
  // yaw 0 so that "no heading" is yaw 0.
  const Quat qLevel = levelAttitude(f, 0.0);
  double yaw = 0.0;
  a.headingSource = "none";
  if (nMag > 0) {
    m /= static_cast<double>(nMag);
    yaw = magneticYawError(qLevel, m, cfg.declinationDeg * kDegToRad);  // 1.3 step 3
    a.headingSource = "magnetometer";
    a.magFieldUt = m.norm();
    const Vec3 h = qLevel * m;
    a.magDipDeg = std::atan2(-h.z(), std::hypot(h.x(), h.y())) * kRadToDeg;
  }
  if (headingDeg) {
    yaw = *headingDeg * kDegToRad;
    a.headingSource = "given";
  }
  a.q = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * qLevel).normalized();
  a.headingDeg = yaw * kRadToDeg;
  a.gyroBias = cfg.gyroBias ? w : Vec3::Zero();
  a.samples = quiet.size();
  a.seconds = quiet.size() > 1 ? quiet.back().t - quiet.front().t : 0.0;
  a.done = true;
  return a;
}

}  // namespace footnav
