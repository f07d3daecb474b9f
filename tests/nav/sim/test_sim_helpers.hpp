// Shared helpers of the simulator tests: strapdown integrators on the
// simulator's own samples (algorithms.md 1.2 conventions, 2.1 mechanization).
#pragma once

#include "nav/sim/simulator.hpp"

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

}  // namespace footnav::sim::testing
