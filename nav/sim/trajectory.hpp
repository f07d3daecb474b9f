// The simulator's foot trajectory: a sequence of stance and swing phases with
// polynomial profiles, evaluated analytically (position, velocity,
// acceleration, attitude, body rate) at any time. Internal to nav/sim, but
// usable by tests that need the truth between samples.
#pragma once

#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace footnav::sim {

/// One phase of the walk. A swing moves the IMU from p0 by dp with a
/// minimum-jerk profile, lifts it by `lift` and pitches/rolls the foot; a
/// stance holds it flat, still, or sliding by dp over [slideT0, slideT1].
struct Phase {
  enum class Kind { Stance, Swing };
  Kind kind = Kind::Stance;
  double t0 = 0.0;
  double t1 = 0.0;
  Vec3 p0 = Vec3::Zero();
  Vec3 dp = Vec3::Zero();
  Vec3 plannedEnd = Vec3::Zero();  ///< swing: the footfall it lands on
  double yaw0 = 0.0;               ///< rad, foot yaw at t0 (unwrapped)
  double dyaw = 0.0;               ///< rad, yaw change over a swing
  double lift = 0.0;               ///< m, swing
  double pitchAmp = 0.0;           ///< rad, swing (peak toe-down)
  double rollAmp = 0.0;            ///< rad, swing
  double slideT0 = 0.0;            ///< stance slide interval (when dp != 0)
  double slideT1 = 0.0;
  // Heel-to-toe roll of a stance: the foot pitches from pitchIn (toe up, < 0)
  // to flat over loadSeconds about the heel, and from flat to pitchOut (toe
  // down) over riseSeconds about the toe; the IMU sits at heelLever /
  // toeLever (foot frame) from those pivots. A swing starts at pitch0 and
  // ends at pitch1 (its neighbours' roll) and at the offsets off0 / off1 of
  // the IMU from its stances' flat positions.
  double pitchIn = 0.0;
  double pitchOut = 0.0;
  double loadSeconds = 0.0;
  double riseSeconds = 0.0;
  Vec3 heelLever = Vec3::Zero();
  Vec3 toeLever = Vec3::Zero();
  double pitch0 = 0.0;
  double pitch1 = 0.0;
  Vec3 off0 = Vec3::Zero();
  Vec3 off1 = Vec3::Zero();
  /// Stance micro-motion: per degree of freedom (x, y, z in m, nav frame;
  /// roll, pitch, yaw in rad) two sines under a bump envelope over the stance.
  struct Wobble {
    std::array<double, 6> amp{};
    std::array<double, 6> w1{};  ///< rad/s
    std::array<double, 6> w2{};
    std::array<double, 6> ph1{};
    std::array<double, 6> ph2{};
  };
  bool wobbles = false;
  Wobble wobble;
};

/// The IMU's offset (nav frame) from its flat-foot position when the foot
/// pitches by `pitch` about a pivot at `lever` from the IMU (foot frame),
/// with its first two time derivatives for the pitch's rates.
void rollOffset(double yaw, double pitch, double pitchRate, double pitchAcc, const Vec3& lever,
                Vec3& p, Vec3& v, Vec3& a);

/// The kinematic truth at one instant.
struct Kinematics {
  Vec3 p = Vec3::Zero();
  Vec3 v = Vec3::Zero();
  Vec3 a = Vec3::Zero();
  Quat q = Quat::Identity();  ///< q_nb of the IMU
  Vec3 w = Vec3::Zero();      ///< body angular rate of the IMU, rad/s
  double footYaw = 0.0;       ///< rad, unwrapped
};

class Trajectory {
 public:
  /// `phases` contiguous and ordered; mount = IMU orientation on the foot.
  Trajectory(std::vector<Phase> phases, const Quat& mount);

  [[nodiscard]] double duration() const { return m_phases.empty() ? 0.0 : m_phases.back().t1; }
  [[nodiscard]] const std::vector<Phase>& phases() const { return m_phases; }
  /// Truth at t (clamped to [0, duration]). `hint` speeds up increasing t.
  [[nodiscard]] Kinematics at(double t, std::size_t& hint) const;
  [[nodiscard]] Kinematics at(double t) const;

 private:
  [[nodiscard]] std::size_t find(double t, std::size_t hint) const;
  void evalStance(const Phase& ph, double t, Kinematics& k, Vec3& euler, Vec3& eulerRate) const;
  void evalSwing(const Phase& ph, double t, Kinematics& k, Vec3& euler, Vec3& eulerRate) const;
  void addRoll(const Phase& ph, double t, Kinematics& k, Vec3& euler, Vec3& eulerRate) const;
  void addWobble(const Phase& ph, double t, Kinematics& k, Vec3& euler, Vec3& eulerRate) const;

  std::vector<Phase> m_phases;
  Quat m_mount;
  Mat3 m_mountT;  ///< R(mount)^T
};

/// Specific force the IMU measures: f_b = R(q)^T (a_n - g_n), g_n = [0, 0, -g].
[[nodiscard]] Vec3 specificForce(const Kinematics& k);

}  // namespace footnav::sim
