#include "nav/sim/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace footnav::sim {
namespace {

/// Polynomial in tau on [0, 1] with value and first two derivatives.
struct Poly {
  std::array<double, 8> c{};  ///< c[i] * tau^i

  void eval(double x, double& f, double& d1, double& d2) const {
    f = 0.0;
    d1 = 0.0;
    d2 = 0.0;
    for (int i = static_cast<int>(c.size()) - 1; i >= 0; --i) {
      d2 = d2 * x + 2.0 * d1;
      d1 = d1 * x + f;
      f = f * x + c[static_cast<std::size_t>(i)];
    }
  }
};

/// Minimum-jerk 10t^3 - 15t^4 + 6t^5: 0 -> 1, velocity and acceleration 0 at both ends.
constexpr Poly kMinJerk{{0.0, 0.0, 0.0, 10.0, -15.0, 6.0, 0.0, 0.0}};
/// Bump 64 t^3 (1-t)^3: 0 -> 1 (at t = 0.5) -> 0, first two derivatives 0 at the ends.
constexpr Poly kBump{{0.0, 0.0, 0.0, 64.0, -192.0, 192.0, -64.0, 0.0}};

/// Pitch shape t^3 (1-t)^3 (1 - t/0.6), normalized to a peak of 1: toe-down
/// (heel-off) early in the swing, toe-up (about -1/3) before heel strike.
Poly makePitchShape() {
  Poly p{{0.0, 0.0, 0.0, 1.0, -14.0 / 3.0, 8.0, -6.0, 5.0 / 3.0}};
  double peak = 0.0;
  for (int i = 0; i <= 100000; ++i) {
    double f = 0.0;
    double d1 = 0.0;
    double d2 = 0.0;
    p.eval(i * 1e-5, f, d1, d2);
    peak = std::max(peak, f);
  }
  for (double& c : p.c) c /= peak;
  return p;
}

const Poly& pitchShape() {
  static const Poly kShape = makePitchShape();
  return kShape;
}

/// q = Rz(yaw) Ry(pitch) Rx(roll) (algorithms.md 1.2, ZYX).
Quat quatFromEuler(const Vec3& e) {
  const double cr = std::cos(0.5 * e.x());
  const double sr = std::sin(0.5 * e.x());
  const double cp = std::cos(0.5 * e.y());
  const double sp = std::sin(0.5 * e.y());
  const double cy = std::cos(0.5 * e.z());
  const double sy = std::sin(0.5 * e.z());
  return Quat(cy * cp * cr + sy * sp * sr, cy * cp * sr - sy * sp * cr, cy * sp * cr + sy * cp * sr,
              sy * cp * cr - cy * sp * sr);
}

/// Body rates of the ZYX Euler angles (roll, pitch, yaw) and their derivatives.
Vec3 bodyRate(const Vec3& e, const Vec3& ed) {
  const double sr = std::sin(e.x());
  const double cr = std::cos(e.x());
  const double sp = std::sin(e.y());
  const double cp = std::cos(e.y());
  return Vec3(ed.x() - ed.z() * sp, ed.y() * cr + ed.z() * cp * sr, ed.z() * cp * cr - ed.y() * sr);
}

}  // namespace

Trajectory::Trajectory(std::vector<Phase> phases, const Quat& mount)
    : m_phases(std::move(phases)), m_mount(mount.normalized()) {
  m_mountT = m_mount.toRotationMatrix().transpose();
}

std::size_t Trajectory::find(double t, std::size_t hint) const {
  const std::size_t n = m_phases.size();
  if (hint >= n) hint = 0;
  if (t < m_phases[hint].t0) hint = 0;
  while (hint + 1 < n && t >= m_phases[hint].t1) ++hint;
  return hint;
}

void Trajectory::evalStance(const Phase& ph, double t, Kinematics& k, Vec3& euler,
                            Vec3& eulerRate) const {
  k.p = ph.p0;
  k.v.setZero();
  k.a.setZero();
  euler = Vec3(0.0, 0.0, ph.yaw0);
  eulerRate.setZero();
  if (!ph.dp.isZero(0.0) && t > ph.slideT0) {
    if (t >= ph.slideT1) {
      k.p = ph.p0 + ph.dp;
    } else {
      const double dur = ph.slideT1 - ph.slideT0;
      double s = 0.0;
      double s1 = 0.0;
      double s2 = 0.0;
      kMinJerk.eval((t - ph.slideT0) / dur, s, s1, s2);
      k.p = ph.p0 + ph.dp * s;
      k.v = ph.dp * (s1 / dur);
      k.a = ph.dp * (s2 / (dur * dur));
    }
  }
  addRoll(ph, t, k, euler, eulerRate);
  if (ph.wobbles) addWobble(ph, t, k, euler, eulerRate);
}

void Trajectory::addRoll(const Phase& ph, double t, Kinematics& k, Vec3& euler,
                         Vec3& eulerRate) const {
  double th = 0.0;
  double th1 = 0.0;
  double th2 = 0.0;
  const Vec3* lever = nullptr;
  double s = 0.0;
  double s1 = 0.0;
  double s2 = 0.0;
  if (ph.loadSeconds > 0.0 && t < ph.t0 + ph.loadSeconds) {
    const double d = ph.loadSeconds;
    kMinJerk.eval(std::max(0.0, (t - ph.t0) / d), s, s1, s2);
    th = ph.pitchIn * (1.0 - s);
    th1 = -ph.pitchIn * s1 / d;
    th2 = -ph.pitchIn * s2 / (d * d);
    lever = ph.pitchIn <= 0.0 ? &ph.heelLever : &ph.toeLever;  // toe-first landing: about the toe
  } else if (ph.riseSeconds > 0.0 && t > ph.t1 - ph.riseSeconds) {
    const double d = ph.riseSeconds;
    kMinJerk.eval(std::min(1.0, (t - (ph.t1 - d)) / d), s, s1, s2);
    th = ph.pitchOut * s;
    th1 = ph.pitchOut * s1 / d;
    th2 = ph.pitchOut * s2 / (d * d);
    lever = &ph.toeLever;
  }
  if (lever == nullptr) return;
  Vec3 p;
  Vec3 v;
  Vec3 a;
  rollOffset(ph.yaw0, th, th1, th2, *lever, p, v, a);
  k.p += p;
  k.v += v;
  k.a += a;
  euler.y() += th;
  eulerRate.y() += th1;
}

void Trajectory::addWobble(const Phase& ph, double t, Kinematics& k, Vec3& euler,
                           Vec3& eulerRate) const {
  const double dur = ph.t1 - ph.t0;
  if (dur <= 0.0) return;
  // Flat-top envelope: minimum-jerk ramps over the first and last 15 % of the stance.
  const double ramp = 0.15 * dur;
  double r = 0.0;
  double r1 = 0.0;
  double r2 = 0.0;
  double f = 0.0;
  double f1 = 0.0;
  double f2 = 0.0;
  kMinJerk.eval(std::clamp((t - ph.t0) / ramp, 0.0, 1.0), r, r1, r2);
  kMinJerk.eval(std::clamp((ph.t1 - t) / ramp, 0.0, 1.0), f, f1, f2);
  if (t - ph.t0 >= ramp) r1 = r2 = 0.0;
  if (ph.t1 - t >= ramp) f1 = f2 = 0.0;
  r1 /= ramp;
  r2 /= ramp * ramp;
  f1 /= -ramp;  // d/dt of (t1 - t) / ramp is -1 / ramp
  f2 /= ramp * ramp;
  const double b = r * f;
  const double b1 = r1 * f + r * f1;
  const double b2 = r2 * f + 2.0 * r1 * f1 + r * f2;
  const double tt = t - ph.t0;
  const Phase::Wobble& w = ph.wobble;
  for (std::size_t i = 0; i < 6; ++i) {
    const double x1 = w.w1[i] * tt + w.ph1[i];
    const double x2 = w.w2[i] * tt + w.ph2[i];
    const double j = w.amp[i] * (std::sin(x1) + 0.5 * std::sin(x2));
    const double j1 = w.amp[i] * (w.w1[i] * std::cos(x1) + 0.5 * w.w2[i] * std::cos(x2));
    const double j2 =
        -w.amp[i] * (w.w1[i] * w.w1[i] * std::sin(x1) + 0.5 * w.w2[i] * w.w2[i] * std::sin(x2));
    const double d = b * j;
    const double d1 = b1 * j + b * j1;
    const double d2 = b2 * j + 2.0 * b1 * j1 + b * j2;
    const auto axis = static_cast<Eigen::Index>(i % 3);
    if (i < 3) {
      k.p[axis] += d;
      k.v[axis] += d1;
      k.a[axis] += d2;
    } else {
      euler[axis] += d;
      eulerRate[axis] += d1;
    }
  }
}

void Trajectory::evalSwing(const Phase& ph, double t, Kinematics& k, Vec3& euler,
                           Vec3& eulerRate) const {
  const double dur = ph.t1 - ph.t0;
  const double tau = std::clamp((t - ph.t0) / dur, 0.0, 1.0);
  double s = 0.0;
  double s1 = 0.0;
  double s2 = 0.0;
  double b = 0.0;
  double b1 = 0.0;
  double b2 = 0.0;
  double pt = 0.0;
  double pt1 = 0.0;
  double pt2 = 0.0;
  kMinJerk.eval(tau, s, s1, s2);
  kBump.eval(tau, b, b1, b2);
  pitchShape().eval(tau, pt, pt1, pt2);
  const Vec3 up = Vec3::UnitZ() * ph.lift;
  // With heel-to-toe roll the swing starts and ends where the IMU is at
  // toe-off and heel strike, off0 / off1 away from the flat-foot positions.
  const Vec3 dp = ph.dp + ph.off1 - ph.off0;
  const double dpitch = ph.pitch1 - ph.pitch0;
  k.p = ph.p0 + ph.off0 + dp * s + up * b;
  k.v = (dp * s1 + up * b1) / dur;
  k.a = (dp * s2 + up * b2) / (dur * dur);
  euler = Vec3(ph.rollAmp * b, ph.pitchAmp * pt + ph.pitch0 + dpitch * s, ph.yaw0 + ph.dyaw * s);
  eulerRate = Vec3(ph.rollAmp * b1, ph.pitchAmp * pt1 + dpitch * s1, ph.dyaw * s1) / dur;
}

Kinematics Trajectory::at(double t, std::size_t& hint) const {
  Kinematics k;
  if (m_phases.empty()) return k;
  t = std::clamp(t, 0.0, duration());
  hint = find(t, hint);
  const Phase& ph = m_phases[hint];
  Vec3 euler;
  Vec3 eulerRate;
  if (ph.kind == Phase::Kind::Stance) {
    evalStance(ph, t, k, euler, eulerRate);
  } else {
    evalSwing(ph, t, k, euler, eulerRate);
  }
  k.footYaw = euler.z();
  // IMU attitude = foot attitude composed with the mount; rate seen in the IMU frame.
  k.q = quatFromEuler(euler) * m_mount;
  k.w = m_mountT * bodyRate(euler, eulerRate);
  return k;
}

Kinematics Trajectory::at(double t) const {
  std::size_t hint = 0;
  return at(t, hint);
}

void rollOffset(double yaw, double pitch, double pitchRate, double pitchAcc, const Vec3& lever,
                Vec3& p, Vec3& v, Vec3& a) {
  // Ry(pitch) * lever and its derivatives with respect to the pitch.
  const double c = std::cos(pitch);
  const double sn = std::sin(pitch);
  const double lx = lever.x();
  const double lz = lever.z();
  const Vec3 r0(lx * c + lz * sn, lever.y(), -lx * sn + lz * c);
  const Vec3 d1(-lx * sn + lz * c, 0.0, -lx * c - lz * sn);
  const Vec3 d2(-lx * c - lz * sn, 0.0, lx * sn - lz * c);
  const Eigen::AngleAxisd rz(yaw, Vec3::UnitZ());
  p = rz * (r0 - lever);
  v = rz * (d1 * pitchRate);
  a = rz * (d2 * (pitchRate * pitchRate) + d1 * pitchAcc);
}

Vec3 specificForce(const Kinematics& k) {
  const Vec3 aMinusG = k.a + Vec3(0.0, 0.0, kStandardGravity);
  return k.q.conjugate() * aMinusG;
}

}  // namespace footnav::sim
