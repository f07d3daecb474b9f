// Strapdown mechanization (algorithms.md 2.1): mid-interval attitude for the
// specific force, trapezoidal position. Shared by INS, KF and OEKF.
#pragma once

#include "nav/types.hpp"

namespace footnav {

/// What the error-state model needs from one mechanization step.
struct MechanizationStep {
  Mat3 cMid = Mat3::Identity();  ///< C_b^n at mid-interval
  Vec3 fn = Vec3::Zero();        ///< specific force in n, m/s^2
};

/// q_{k+1} = normalize(q_k (x) Exp(w dt)); also returns the mid-interval attitude.
void propagateAttitude(Quat& q, const Vec3& w, double dt, Quat* qMid);

/// v and p forward with the specific force already rotated into n (2.1).
inline void integrateVelocityPosition(Vec3& p, Vec3& v, const Vec3& fn, double dt, double gravity) {
  const Vec3 a = fn + Vec3(0.0, 0.0, -gravity);  // a^n = f^n + g^n
  const Vec3 v0 = v;
  v += a * dt;
  p += 0.5 * (v0 + v) * dt;
}

/// One full step of p, v, q with bias-corrected f and w (2.1).
MechanizationStep mechanize(Vec3& p, Vec3& v, Quat& q, const Vec3& f, const Vec3& w, double dt,
                            double gravity);

}  // namespace footnav
