#include "nav/ins/strapdown.hpp"

#include "nav/attitude/rotation.hpp"

namespace footnav {

void propagateAttitude(Quat& q, const Vec3& w, double dt, Quat* qMid) {
  const Vec3 dtheta = w * dt;
  if (qMid != nullptr) *qMid = (q * quatExp(0.5 * dtheta)).normalized();
  q = (q * quatExp(dtheta)).normalized();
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
