// What an export needs of a walk, as plain values (issue 6, "Export"): the
// tracks of each estimator in the exported-track layout of log-format.md
// section 4, the reference, the metadata, the parameters and the
// `footnav-metrics/1` object of cli.md. The window fills it from its Walk;
// tests fill it from `footnav-cli process --out --json`.
#pragma once

#include "nav/config.hpp"
#include "nav/io/log_io.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <QString>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace footnav::app {

/// One estimator's track.
struct ExportTrack {
  EstimatorId id = EstimatorId::Oekf;
  std::vector<io::TrackRow> rows;
};

struct WalkExportData {
  QString logName;                      ///< file name (or live source) the walk came from
  Metadata meta;                        ///< the log's `# key: value` lines (`started`, `device`)
  PipelineConfig config;                ///< every parameter of the run
  QString configSource = "defaults";    ///< profile file the parameters came from
  std::vector<ExportTrack> tracks;      ///< INS, KF, OEKF (those that ran)
  std::vector<TruthPoint> truth;        ///< timed reference, may be empty
  std::vector<Checkpoint> checkpoints;  ///< surveyed or placed points, may be empty
  /// Each checkpoint's distance (m) to the OEKF track as the window shows it
  /// (same order; empty or NaN where unknown).
  std::vector<double> checkpointDistM;
  nlohmann::json metrics;  ///< `footnav-metrics/1` (cli.md), null when unknown
  /// Receiver counters and log statistics, in the order to show them.
  std::vector<std::pair<QString, std::uint64_t>> counters;
  QString aligned;  ///< "heading@1m" when the tracks were rotated onto the truth
};

/// "INS", "KF", "OEKF".
[[nodiscard]] QString estimatorLabel(EstimatorId id);
/// The window's colours (ui/theme.hpp estimatorColor), as 0xRRGGBB.
[[nodiscard]] std::uint32_t estimatorRgb(EstimatorId id);

}  // namespace footnav::app
