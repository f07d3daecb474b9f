// Quaternion helpers (algorithms.md 1.2): Hamilton, scalar first, q = q_nb
// rotates body to nav; body increments multiply on the right, nav-frame
// corrections on the left.
#pragma once

#include "nav/types.hpp"

#include <algorithm>
#include <cmath>

namespace footnav {

/// Exp(theta) = [cos(|theta|/2); sin(|theta|/2) theta/|theta|] (1.2).
[[nodiscard]] inline Quat quatExp(const Vec3& theta) {
  const double a2 = theta.squaredNorm();
  if (a2 < 4e-4) {
    // |theta| < 0.02 rad (every stance sample, most swing samples at 100 Hz):
    // the series of cos(a/2) and sin(a/2)/a to (a/2)^6; the first term left
    // out is below 3e-21, far under double precision, and no sin/cos is called.
    const double x2 = 0.25 * a2;  // (a/2)^2
    const double c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0));
    const double s = 0.5 * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0)));
    return Quat(c, s * theta.x(), s * theta.y(), s * theta.z());
  }
  const double a = std::sqrt(a2);
  const double s = std::sin(0.5 * a) / a;
  return Quat(std::cos(0.5 * a), s * theta.x(), s * theta.y(), s * theta.z());
}

[[nodiscard]] inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// Roll, pitch, yaw (rad) of C_b^n = Rz(yaw) Ry(pitch) Rx(roll).
[[nodiscard]] inline Vec3 rollPitchYaw(const Quat& q) {
  const Mat3 c = q.toRotationMatrix();
  const double pitch = std::asin(std::clamp(-c(2, 0), -1.0, 1.0));
  const double roll = std::atan2(c(2, 1), c(2, 2));
  const double yaw = std::atan2(c(1, 0), c(0, 0));
  return {roll, pitch, yaw};
}

[[nodiscard]] inline Quat fromRollPitchYaw(double roll, double pitch, double yaw) {
  return Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
              Eigen::AngleAxisd(roll, Vec3::UnitX()));
}

/// The level attitude whose body "up" is `upBody` (a still module's specific
/// force), with the given yaw: roll and pitch from gravity (algorithms.md 1.3
/// step 2), the yaw FromTwoVectors would introduce replaced by `yaw`.
[[nodiscard]] inline Quat levelAttitude(const Vec3& upBody, double yaw) {
  const Quat tilt = Quat::FromTwoVectors(upBody.normalized(), Vec3::UnitZ());
  const Vec3 rpy = rollPitchYaw(tilt);
  return fromRollPitchYaw(rpy.x(), rpy.y(), yaw);
}

/// Wraps an angle to (-pi, pi].
[[nodiscard]] inline double wrapPi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

/// Yaw (rad) of body x from East, CCW, of the attitude q.
[[nodiscard]] inline double yawOf(const Quat& q) { return rollPitchYaw(q).z(); }

/// Heading error (rad) such that Rz(err) * h_est points along magnetic north
/// (sin D, cos D): the yaw-only error of algorithms.md 3.2 step 3.
[[nodiscard]] inline double magneticYawError(const Quat& q, const Vec3& magBody,
                                             double declinationRad) {
  const Vec3 h = q * magBody;
  const double nx = std::sin(declinationRad);
  const double ny = std::cos(declinationRad);
  return std::atan2(h.x() * ny - h.y() * nx, h.x() * nx + h.y() * ny);
}

}  // namespace footnav
