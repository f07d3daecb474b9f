// Core value types shared by every stage of the navigation core.
// Frames (log-format.md): navigation frame local ENU in metres; body frame
// x toward the toes, y left, z up; a flat, still module reads about +g on z.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace footnav {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;
/// Standard gravity, m/s^2 (algorithms.md 1.1).
inline constexpr double kStandardGravity = 9.80665;

/// One IMU reading in the module's body frame, stamped with the module clock.
struct ImuSample {
  double t = 0.0;                   ///< s, module clock (unwrapped), from walk start
  Vec3 acc = Vec3::Zero();          ///< specific force, m/s^2
  Vec3 gyr = Vec3::Zero();          ///< angular rate, rad/s
  Vec3 mag = Vec3::Constant(kNaN);  ///< magnetic field, uT; NaN where no reading
  std::uint64_t seq = 0;            ///< module sample counter (unwrapped) when hasSeq
  bool hasSeq = false;

  [[nodiscard]] bool hasMag() const { return mag.allFinite(); }
};

/// A point of a reference trajectory (log-format.md section 2).
struct TruthPoint {
  double t = 0.0;         ///< s, same time base as the log
  Vec3 p = Vec3::Zero();  ///< ENU position, m
  double yawDeg = kNaN;   ///< optional yaw, deg about z, 0 along +x, CCW positive
};

/// A surveyed point the walker passed (log-format.md section 3).
struct Checkpoint {
  double x = 0.0;
  double y = 0.0;
  std::string label;
};

/// Ordered metadata of a log (`# key: value` lines); unknown keys are kept.
using Metadata = std::vector<std::pair<std::string, std::string>>;

/// Returns the value of `key` or `fallback`.
[[nodiscard]] inline std::string metaValue(const Metadata& meta, const std::string& key,
                                           const std::string& fallback = {}) {
  for (const auto& [k, v] : meta) {
    if (k == key) return v;
  }
  return fallback;
}

}  // namespace footnav
