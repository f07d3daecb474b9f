// The window's Walk (app/walk.hpp) as the plain WalkExportData every export
// takes. Tracks and metrics are the run host's (app/run_host.hpp), so what
// the window exports is what `footnav-cli process` writes for the same walk.
#pragma once

#include "app/export/export_data.hpp"
#include "app/export/geo_export.hpp"
#include "app/export/report_pdf.hpp"
#include "app/run_host.hpp"
#include "app/walk.hpp"

#include <nlohmann/json.hpp>

namespace footnav::app {

/// A snapshot of `walk` and its current run. Reads the append-only stores up
/// to the sizes seen on entry, so it is safe while the worker still appends.
/// Without a run the tracks are empty (exports then refuse with a sentence).
/// The tracks and metrics come from the run host (runWalkAgain): the same
/// bytes `footnav-cli process` writes for the walk's file. configSource empty:
/// "defaults" or "settings" (runSetupFor).
[[nodiscard]] WalkExportData exportDataFromWalk(const Walk& walk,
                                                const QString& configSource = QString());

/// The walk's name, metadata, references and receiver counters (no tracks).
[[nodiscard]] WalkExportData exportDataFromWalkMeta(const Walk& walk);

/// Tracks, metrics, parameters and references of a run host's run: what
/// `footnav-cli process` computed, for any export (window or CLI).
void fillFromRun(WalkExportData& data, const RunSetup& setup, const RunCollector& run,
                 const RunStats& stats);

struct WalkExportResult {
  bool ok = false;
  QString message;  ///< one sentence: what was written, or why not
  QStringList files;
};

/// Everything the window exports for a walk, into `dir` (`footnav FILE
/// --export DIR`): track_<filter>.csv and zupt.csv (the bytes of `footnav-cli
/// process FILE --out DIR`), metrics.json (`process --json`), report.pdf, and
/// tracks.geojson where the plan has an anchor. Any thread but the GUI's.
[[nodiscard]] WalkExportResult exportWalkTo(const Walk& walk, const QString& dir,
                                            const std::optional<GeoAnchor>& anchor,
                                            const ReportOptions& report = {},
                                            const MapSetup* map = nullptr);

}  // namespace footnav::app
