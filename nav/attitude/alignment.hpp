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
[[nodiscard]] Alignment alignStill(const std::vector<ImuSample>& samples,
                                   const AlignmentConfig& cfg, std::optional<double> headingDeg);

}  // namespace footnav
