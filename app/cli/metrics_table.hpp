// The text report of `process` (and, as cli.md asks, of `live`): log, ZUPT,
// heading, the Table 4 errors when a reference was given, final positions;
// read from the `footnav-metrics/1` object (app/run_host.hpp metricsJson).
#pragma once

#include <nlohmann/json.hpp>

namespace footnav::cli {

void printMetricsTable(const nlohmann::json& m);

}  // namespace footnav::cli
