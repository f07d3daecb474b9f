#include "nav/attitude/fusion.hpp"

#include "nav/attitude/rotation.hpp"

#include <algorithm>
#include <cmath>

namespace footnav {

bool magneticGate(const Quat& q, const Vec3& magBody, double refField, double refDipDeg, double tol,
                  double dipTolDeg) {
  if (!magBody.allFinite() || refField <= 0.0) return false;
  const double field = magBody.norm();
  if (std::abs(field - refField) > tol * refField) return false;
  const Vec3 h = q * magBody;
  const double dip = std::atan2(-h.z(), std::hypot(h.x(), h.y())) * kRadToDeg;
  return std::abs(dip - refDipDeg) <= dipTolDeg;
}

AttitudeFusion::AttitudeFusion(const FusionConfig& cfg, double gravity)
    : m_cfg(cfg), m_gravity(gravity) {}

void AttitudeFusion::reset(const Quat& q, const Vec3& gyroBias, double magFieldUt, double magDipDeg,
                           double declinationRad) {
  m_q = q;
  m_integral = (-gyroBias).cwiseMax(-m_cfg.integralMax).cwiseMin(m_cfg.integralMax);
  m_magRef = magFieldUt;
  m_dipRefDeg = magDipDeg;
  m_declination = declinationRad;
}

void AttitudeFusion::update(const ImuSample& s, double dt, bool stance) {
  const Vec3 up = m_q.conjugate() * Vec3::UnitZ();  // step 1: estimated up in b
  const double fNorm = s.acc.norm();
  m_accGate = (!m_cfg.stanceOnly || stance) && fNorm > 0.0 &&
              std::abs(fNorm - m_gravity) < m_cfg.accGate && s.gyr.norm() < m_cfg.gyroGate;
  Vec3 e = Vec3::Zero();
  if (m_accGate) {
    // Ramped weight w_a = 1 - ||f|-g| / delta_a (3.3).
    const double wa = std::max(0.0, 1.0 - std::abs(fNorm - m_gravity) / m_cfg.accGate);
    e += wa * (s.acc / fNorm).cross(up);  // step 2
  }
  m_magGate = m_cfg.useMagnetometer && m_accGate &&
              magneticGate(m_q, s.mag, m_magRef, m_dipRefDeg, 0.1, 5.0);
  if (m_magGate) {
    // Step 3: yaw-only error about n's vertical, rotated into b.
    const double yawErr = magneticYawError(m_q, s.mag, m_declination);
    e += m_cfg.magWeight * (m_q.conjugate() * Vec3(0.0, 0.0, yawErr));
  }
  if (m_accGate || m_magGate) {  // step 5, with anti-windup; frozen otherwise
    m_integral =
        (m_integral + m_cfg.ki * e * dt).cwiseMax(-m_cfg.integralMax).cwiseMin(m_cfg.integralMax);
  }
  const Vec3 wc = s.gyr + m_cfg.kp * e + m_integral;  // step 6
  m_q = (m_q * quatExp(wc * dt)).normalized();        // step 7
}

}  // namespace footnav
