// Initial alignment from the first still seconds (algorithms.md 1.3).
#pragma once

#include "nav/config.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <optional>
#include <vector>

namespace footnav {

/// Averages the still samples and returns roll/pitch from gravity, heading
/// from the tilt-compensated magnetometer (or `headingDeg` when given, which
/// wins), and the gyro bias. `samples` must be non-empty.
/// How many leading samples of a still window are quiet: the window is cut
/// where the angular rate leaves the noise of its first part (the foot
/// starting to move), less a guard. All of them when the window stays quiet.
[[nodiscard]] std::size_t quietPrefix(const std::vector<ImuSample>& samples,
                                      const AlignmentConfig& cfg);

[[nodiscard]] Alignment alignStill(const std::vector<ImuSample>& samples,
                                   const AlignmentConfig& cfg, std::optional<double> headingDeg);

}  // namespace footnav
