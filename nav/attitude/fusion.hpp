// PI-controlled complementary filter of gyro, accelerometer and magnetometer
// (seed paper 2.1.4, eqs. 3-5), implemented as Mahony's explicit
// complementary filter on the quaternion (algorithms.md 3.1-3.3, [I-3]).
#pragma once

#include "nav/config.hpp"
#include "nav/types.hpp"

namespace footnav {

class AttitudeFusion {
 public:
  AttitudeFusion(const FusionConfig& cfg, double gravity);

  /// Starts from the aligned attitude; the integral term starts at -gyroBias
  /// (in steady state b_I -> -b_g), and the magnetometer references.
  void reset(const Quat& q, const Vec3& gyroBias, double magFieldUt, double magDipDeg,
             double declinationRad);

  /// Sets the attitude (after a gap in the data), keeping the integral term
  /// and the magnetometer references.
  void setAttitude(const Quat& q) { m_q = q.normalized(); }

  /// One step (3.2 steps 1-7). `stance` opens the accelerometer gate (3.3).
  void update(const ImuSample& s, double dt, bool stance);

  [[nodiscard]] const Quat& attitude() const { return m_q; }
  [[nodiscard]] const Vec3& integral() const { return m_integral; }
  [[nodiscard]] bool accGateOpen() const { return m_accGate; }
  [[nodiscard]] bool magGateOpen() const { return m_magGate; }

 private:
  FusionConfig m_cfg;
  double m_gravity;
  Quat m_q = Quat::Identity();
  Vec3 m_integral = Vec3::Zero();
  double m_magRef = 0.0;
  double m_dipRefDeg = 0.0;
  double m_declination = 0.0;
  bool m_accGate = false;
  bool m_magGate = false;
};

/// Magnetometer plausibility gate shared by fusion and heading aiding
/// (3.3): field strength within `tol` of the reference and dip within `dipTolDeg`.
[[nodiscard]] bool magneticGate(const Quat& q, const Vec3& magBody, double refField,
                                double refDipDeg, double tol, double dipTolDeg);

}  // namespace footnav
