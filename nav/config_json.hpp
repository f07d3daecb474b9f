// PipelineConfig <-> JSON, through the parameter table (nav/param_table.hpp).
// Missing keys keep their defaults; unknown keys are an error naming the key,
// so a typo in a profile is never silently ignored; a value of the wrong type
// or outside the table's range is an error naming key, value and range.
#pragma once

#include "nav/config.hpp"
#include "nav/param_table.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace footnav {

[[nodiscard]] nlohmann::json toJson(const PipelineConfig& cfg);
/// One parameter value as its JSON (number, bool or string).
[[nodiscard]] nlohmann::json toJson(const ParamValue& v);
/// Throws std::invalid_argument("config: unknown key 'kf.sigmaZup'",
/// "config: detector.gyroMax = 99999 is outside 0..100 rad/s") and the like.
[[nodiscard]] PipelineConfig configFromJson(const nlohmann::json& j);
[[nodiscard]] PipelineConfig loadConfigFile(const std::string& path);
void saveConfigFile(const std::string& path, const PipelineConfig& cfg);

}  // namespace footnav
