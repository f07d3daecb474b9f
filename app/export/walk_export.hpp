// The window's Walk (app/walk.hpp) as the plain WalkExportData every export
// takes. The metrics are the worker's (RunSummary, computed with nav/eval as
// `process` does), laid out as cli.md's `footnav-metrics/1` object so the
// report reads one format whether the walk came from the window or the CLI.
#pragma once

#include "app/export/export_data.hpp"
#include "app/walk.hpp"

#include <nlohmann/json.hpp>

namespace footnav::app {

/// A snapshot of `walk` and its current run. Reads the append-only stores up
/// to the sizes seen on entry, so it is safe while the worker still appends.
/// Without a run the tracks are empty (exports then refuse with a sentence).
[[nodiscard]] WalkExportData exportDataFromWalk(
    const Walk& walk, const QString& configSource = QStringLiteral("settings"));

/// RunSummary and the run's epochs -> `footnav-metrics/1` (cli.md).
[[nodiscard]] nlohmann::json metricsFromRun(const Walk& walk, const Run& run);

}  // namespace footnav::app
