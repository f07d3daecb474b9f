// Footfalls along a route and the stance/swing phases between them
// (simulator.hpp GaitConfig). Internal to nav/sim.
#pragma once

#include "nav/sim/simulator.hpp"
#include "nav/sim/trajectory.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace footnav::sim {

/// A planned footfall: where the foot lands and the stance yaw before/after
/// the turn at that point (equal unless the foot turns in place there).
struct Footfall {
  Vec3 pos = Vec3::Zero();
  double yawIn = 0.0;   ///< rad, yaw the foot lands with
  double yawOut = 0.0;  ///< rad, yaw the foot leaves with
  bool pivot = false;   ///< turn in place here
};

/// Footfalls from the first waypoint to the last: round(length / stride)
/// strides (at least 1) per piece so footfalls land on every waypoint; with
/// `running`, the middle third of the distance is cut off into pieces walked
/// with the running stride. `runningStride[j]` tells stride j -> j+1.
struct FootfallPlan {
  std::vector<Footfall> footfalls;
  std::vector<bool> runningStride;
};

[[nodiscard]] FootfallPlan planFootfalls(const std::vector<Checkpoint>& route,
                                         const GaitConfig& gait);

/// The phases: still, (swing, stance)..., swing, still. Yaw continuous (unwrapped).
[[nodiscard]] std::vector<Phase> planPhases(const FootfallPlan& plan, const GaitConfig& gait,
                                            double stillSeconds);

/// Stance micro-motion (GaitConfig::stanceJitterMm / Deg): draws each
/// stance's wobble from its own random stream. No-op when both are 0.
void addStanceMotion(std::vector<Phase>& phases, const GaitConfig& gait, std::uint64_t seed,
                     std::uint64_t stream);

/// Re-chains positions after stances got slides: each phase starts where the
/// previous ended; swings still land on their planned footfall.
void chainPositions(std::vector<Phase>& phases);

/// "a, b, c": the names an unknown-name error lists.
[[nodiscard]] std::string joinNames(const std::vector<std::string>& names);

/// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrapPi(double a);

}  // namespace footnav::sim
