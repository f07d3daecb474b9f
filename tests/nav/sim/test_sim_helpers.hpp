// Shared helpers of the simulator tests: strapdown integrators on the
// simulator's own samples (algorithms.md 1.2 conventions, 2.1 mechanization).
#pragma once

#include "nav/sim/simulator.hpp"
#include "nav/sim/trajectory.hpp"

#include <algorithm>

#include <vector>

namespace footnav::sim::testing {

struct NavState {
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Quat q = Quat::Identity();
};

/// q' = 0.5 q (x) [0, w], v' = R(q) f + g_n, p' = v.
struct NavRate {
  Vec3 dp = Vec3::Zero();
  Vec3 dv = Vec3::Zero();
  Quat dq = Quat(0.0, 0.0, 0.0, 0.0);
};

inline NavRate navRate(const NavState& s, const Vec3& f, const Vec3& w) {
  NavRate r;
  r.dp = s.v;
  r.dv = s.q * f + Vec3(0.0, 0.0, -kStandardGravity);
  const Quat wq(0.0, w.x(), w.y(), w.z());
  r.dq.coeffs() = 0.5 * (s.q * wq).coeffs();
  return r;
}

inline NavState advance(const NavState& s, const NavRate& r, double h) {
  NavState o;
  o.p = s.p + r.dp * h;
  o.v = s.v + r.dv * h;
  o.q.coeffs() = s.q.coeffs() + r.dq.coeffs() * h;
  return o;
}

/// Classic RK4 with step 2/rate over samples k, k+1, k+2 (k even): the
/// middle sample is the half-step evaluation. Returns one state per sample
/// pair end (index k+2), starting from `s0` at sample 0.
inline std::vector<NavState> integrateRk4(const std::vector<ImuSample>& imu, NavState s,
                                          std::vector<std::size_t>& at) {
  std::vector<NavState> out{s};
  at = {0};
  for (std::size_t k = 0; k + 2 < imu.size(); k += 2) {
    const double h = imu[k + 2].t - imu[k].t;
    const NavRate k1 = navRate(s, imu[k].acc, imu[k].gyr);
    const NavRate k2 = navRate(advance(s, k1, h / 2), imu[k + 1].acc, imu[k + 1].gyr);
    const NavRate k3 = navRate(advance(s, k2, h / 2), imu[k + 1].acc, imu[k + 1].gyr);
    const NavRate k4 = navRate(advance(s, k3, h), imu[k + 2].acc, imu[k + 2].gyr);
    s.p += h / 6 * (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp);
    s.v += h / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
    s.q.coeffs() +=
        h / 6 * (k1.dq.coeffs() + 2 * k2.dq.coeffs() + 2 * k3.dq.coeffs() + k4.dq.coeffs());
    s.q.normalize();
    out.push_back(s);
    at.push_back(k + 2);
  }
  return out;
}

/// Exp(theta) of algorithms.md 1.2.
inline Quat expMap(const Vec3& th) {
  const double a = th.norm();
  if (a < 1e-8) return Quat(1.0, th.x() / 2, th.y() / 2, th.z() / 2).normalized();
  return Quat(Eigen::AngleAxisd(a, th / a));
}

/// The mid-point mechanization of algorithms.md 2.1, with the interval's rate
/// and specific force taken as the mean of its two end samples.
inline std::vector<NavState> integrateMidpoint(const std::vector<ImuSample>& imu, NavState s) {
  std::vector<NavState> out{s};
  for (std::size_t k = 1; k < imu.size(); ++k) {
    const double dt = imu[k].t - imu[k - 1].t;
    const Vec3 w = 0.5 * (imu[k].gyr + imu[k - 1].gyr);
    const Vec3 f = 0.5 * (imu[k].acc + imu[k - 1].acc);
    const Vec3 dth = w * dt;
    const Quat qMid = s.q * expMap(dth / 2);
    const Vec3 a = qMid * f + Vec3(0.0, 0.0, -kStandardGravity);
    const Vec3 v1 = s.v + a * dt;
    s.p += 0.5 * (s.v + v1) * dt;
    s.v = v1;
    s.q = (s.q * expMap(dth)).normalized();
    out.push_back(s);
  }
  return out;
}

/// Angular rate from two attitudes h apart: 2 log(q0^-1 q1) / h.
inline Vec3 rateFromQuats(const Quat& q0, const Quat& q1, double h) {
  const Eigen::AngleAxisd aa(q0.conjugate() * q1);
  return aa.axis() * aa.angle() / h;
}

/// Worst gap between the analytic derivatives of a trajectory and central
/// differences (h = 1e-5 s), sampled every `step` s from t = 0.0013 s.
struct DerivativeErrors {
  double v = 0.0;  ///< m/s
  double a = 0.0;  ///< m/s^2
  double w = 0.0;  ///< rad/s
};

inline DerivativeErrors derivativeErrors(const Trajectory& traj, double step) {
  const double h = 1e-5;
  DerivativeErrors e;
  for (double t = 0.0013; t < traj.duration() - h; t += step) {
    const Kinematics k0 = traj.at(t - h);
    const Kinematics k = traj.at(t);
    const Kinematics k1 = traj.at(t + h);
    e.v = std::max(e.v, ((k1.p - k0.p) / (2 * h) - k.v).norm());
    e.a = std::max(e.a, ((k1.v - k0.v) / (2 * h) - k.a).norm());
    // Rate at t from the attitudes at t - h and t + h (central, body frame).
    e.w = std::max(e.w, (rateFromQuats(k0.q, k1.q, 2 * h) - k.w).norm());
  }
  return e;
}

}  // namespace footnav::sim::testing
