// Shared by `process` and `live`: run the pipeline over samples, collect the
// three tracks, compute the metrics JSON of cli.md and write the track files.
#pragma once

#include "app/walk.hpp"
#include "nav/config.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/map/map_filter.hpp"
#include "nav/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace footnav::cli {

/// What a run is judged against and how it starts (cli.md `process`).
struct RunSetup {
  PipelineConfig config;
  std::vector<TruthPoint> truth;
  std::vector<Checkpoint> checkpoints;
  std::optional<double> headingDeg;  ///< --heading
  std::array<bool, kEstimatorCount> filters{true, true, true};
  std::string logName;                    ///< recorded in the track files
  std::string configSource = "defaults";  ///< file the config came from
  /// --plan: the plan's walls; with mapStart, the map estimator runs too.
  std::shared_ptr<const map::WallGrid> walls;
  std::optional<map::MapStart> mapStart;  ///< --start X,Y,YAW_DEG
  map::MapConfig mapConfig;
  std::string planName;
};

/// The start pose cli.md prescribes: first truth row, else first checkpoint,
/// else the origin; heading from --heading, else the magnetometer (the
/// pipeline's alignment), else the truth's yaw, else 0.
[[nodiscard]] StartPose startPose(const RunSetup& setup, bool logHasMag);

/// Collects epochs as they come (the window and `live` feed it incrementally).
class RunCollector {
 public:
  explicit RunCollector(const std::array<bool, kEstimatorCount>& filters);
  /// Also runs the map estimator over the epochs (RunSetup::walls, mapStart).
  RunCollector(const std::array<bool, kEstimatorCount>& filters, const RunSetup& setup);
  void add(const NavEpoch& e);
  void addAll(const std::vector<NavEpoch>& epochs) {
    for (const auto& e : epochs) add(e);
  }
  [[nodiscard]] std::size_t size() const { return m_count; }
  [[nodiscard]] const std::vector<io::TrackRow>& rows(EstimatorId id) const {
    return m_rows[static_cast<std::size_t>(id)];
  }
  [[nodiscard]] std::vector<io::TrackRow>& rows(EstimatorId id) {
    return m_rows[static_cast<std::size_t>(id)];
  }
  /// Stationary intervals [t0, t1] of the final detector decision.
  [[nodiscard]] const std::vector<std::pair<double, double>>& zupt() const { return m_zupt; }
  [[nodiscard]] double stationaryFraction() const;
  /// Closes an open stance interval at the last sample; with the map
  /// estimator, replaces its live track by the smoothed one (`smooth`).
  void close(bool smooth = true);
  [[nodiscard]] bool hasMap() const { return m_map != nullptr; }
  [[nodiscard]] const std::vector<io::TrackRow>& mapRows() const { return m_mapRows; }
  [[nodiscard]] const map::MapFilter* mapFilter() const { return m_map.get(); }
  /// Also keep every epoch in the window's compact form (detector statistics,
  /// fusion attitude): `figures` plots them beside the tracks.
  void keepEpochs(bool on) { m_keepEpochs = on; }
  [[nodiscard]] const std::vector<app::EpochRec>& epochs() const { return m_epochs; }

 private:
  void addMap(const NavEpoch& e);
  std::unique_ptr<map::MapFilter> m_map;
  std::vector<map::MapPoint> m_mapPoints;
  std::vector<io::TrackRow> m_mapRows;
  std::array<bool, kEstimatorCount> m_filters;
  std::array<std::vector<io::TrackRow>, kEstimatorCount> m_rows;
  std::vector<app::EpochRec> m_epochs;
  bool m_keepEpochs = false;
  std::vector<std::pair<double, double>> m_zupt;
  std::size_t m_count = 0;
  std::size_t m_stance = 0;
  bool m_inStance = false;
  double m_stanceStart = 0.0;
  double m_lastT = 0.0;
};

struct RunStats {
  io::LogStats log;
  double durationS = 0.0;
  double rateHz = 0.0;
  std::size_t samples = 0;
  double seconds = 0.0;  ///< processing wall time
  Alignment alignment;
  std::size_t irregularSteps = 0;    ///< dt outside the nominal band (Pipeline::clampedSteps)
  std::size_t impulsesReplaced = 0;  ///< Pipeline::impulsesReplaced
  RunCounters counters;              ///< Pipeline::counters (gaps, stance watchdog)

  /// What the pipeline itself reports: alignment and its counters.
  void takeFrom(const Pipeline& p) {
    alignment = p.alignment();
    irregularSteps = p.clampedSteps();
    impulsesReplaced = p.impulsesReplaced();
    counters = p.counters();
  }
};

/// Runs the pipeline over a whole log (the offline path of `process`).
/// With `keepEpochs` the collector also keeps the epochs (RunCollector::keepEpochs).
[[nodiscard]] RunCollector runLog(const io::WalkLog& log, const RunSetup& setup, RunStats& stats,
                                  bool keepEpochs = false);

/// Applies "heading@1m" where cli.md asks for it; returns true if it did.
bool alignHeadingsIfNeeded(RunCollector& run, const RunSetup& setup, bool logHasMag);

/// The `footnav-metrics/1` object of cli.md.
[[nodiscard]] nlohmann::json metricsJson(const RunCollector& run, const RunSetup& setup,
                                         const RunStats& stats, bool headingAligned);

/// The text report of `process` (and, as cli.md asks, of `live`): log, ZUPT,
/// heading, the Table 4 errors when a reference was given, final positions.
void printMetricsTable(const nlohmann::json& m);

/// Writes DIR/track_<filter>.csv (and track_map.csv) and DIR/zupt.csv. Throws std::runtime_error.
void writeOutputs(const std::string& dir, const RunCollector& run, const RunSetup& setup,
                  bool headingAligned);

}  // namespace footnav::cli
