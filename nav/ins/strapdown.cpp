#include "nav/ins/strapdown.hpp"

#include "nav/attitude/rotation.hpp"

namespace footnav {

void propagateAttitude(Quat& q, const Vec3& w, double dt, Quat* qMid) {
  // Constant rate over the step: exp(dtheta) = exp(dtheta/2)^2, so the
  // mid-interval attitude and the full step share one exponential.
  const Quat half = quatExp(0.5 * w * dt);
  const Quat mid = (q * half).normalized();
  if (qMid != nullptr) *qMid = mid;
  q = (mid * half).normalized();
}

MechanizationStep mechanize(Vec3& p, Vec3& v, Quat& q, const Vec3& f, const Vec3& w, double dt,
                            double gravity) {
  Quat qMid;
  propagateAttitude(q, w, dt, &qMid);
  MechanizationStep step;
  step.cMid = qMid.toRotationMatrix();
  step.fn = step.cMid * f;  // rotated at mid-interval (foot rotates fast in swing)
  integrateVelocityPosition(p, v, step.fn, dt, gravity);
  return step;
}

}  // namespace footnav
