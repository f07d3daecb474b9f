#include "nav/attitude/alignment.hpp"

#include "nav/attitude/rotation.hpp"

#include <cmath>

namespace footnav {

Alignment alignStill(const std::vector<ImuSample>& samples, const AlignmentConfig& cfg,
                     std::optional<double> headingDeg) {
  Alignment a;
  Vec3 f = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  Vec3 m = Vec3::Zero();
  std::size_t nMag = 0;
  for (const ImuSample& s : samples) {
    f += s.acc;
    w += s.gyr;
    if (s.hasMag()) {
      m += s.mag;
      ++nMag;
    }
  }
  const double n = static_cast<double>(samples.size());
  f /= n;
  w /= n;
  // Tilt: the rotation that maps measured "up" in b onto n's up (1.3 step 2).
  const Quat qTilt = Quat::FromTwoVectors(f.normalized(), Vec3::UnitZ());
  // Remove the yaw FromTwoVectors may have introduced so that "no heading" is yaw 0.
  const Vec3 rpy = rollPitchYaw(qTilt);
  const Quat qLevel = fromRollPitchYaw(rpy.x(), rpy.y(), 0.0);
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
  a.samples = samples.size();
  a.seconds = samples.size() > 1 ? samples.back().t - samples.front().t : 0.0;
  a.done = true;
  return a;
}

}  // namespace footnav
