// The run host (issue 13): the one layer around nav::Pipeline that the
// window's worker, `footnav-cli process` / `live` / `figures` and the tests
// share. Whatever walk goes in, the same samples (double, as read) reach the
// pipeline with the same start pose, nominal rate, prefilter and heading@1m
// alignment, so the window and the CLI give the same track to the bit. It
// also collects the tracks, computes the `footnav-metrics/1` object of
// cli.md and writes the track files: one implementation of each.
#pragma once

#include "app/walk.hpp"
#include "nav/config.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/io/log_io.hpp"
#include "nav/map/map_filter.hpp"
#include "nav/pipeline.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace footnav::app {

struct MapSetup;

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

/// Where the map estimator starts without a --start: the truth's first row,
/// when it has a yaw (cli.md `process --plan`); none otherwise.
[[nodiscard]] std::optional<map::MapStart> mapStartFromTruth(const std::vector<TruthPoint>& truth);

/// The start pose cli.md prescribes: first truth row, else first checkpoint,
/// else the origin; heading from --heading, else the magnetometer (the
/// pipeline's alignment), else the truth's yaw, else 0.
[[nodiscard]] StartPose startPose(const RunSetup& setup, bool logHasMag);

/// RunHost::Fetch over a window's walk store (the samples as read).
[[nodiscard]] std::function<void(std::size_t, std::size_t, std::vector<ImuSample>&)> storeFetch(
    const Walk& walk);

/// The setup of a window's walk: its references, its source as the log name
/// and `cfg`; config_source "defaults" when cfg is the default, else "settings".
[[nodiscard]] RunSetup runSetupFor(const Walk& walk, const PipelineConfig& cfg);

/// Samples held back before the pipeline starts on a stream whose module
/// announced no rate: the nominal rate is then 1 / their median interval.
inline constexpr std::size_t kRateProbeSamples = 50;
/// The nominal rate of a walk: the announced one, else 1 / the median
/// interval, else (fewer than two samples) 100 Hz, the slowest common module.
[[nodiscard]] double nominalRateHz(double announcedHz, std::span<const ImuSample> samples);

/// True when cli.md's heading@1m applies: a truth, but neither a magnetometer,
/// nor a truth yaw, nor --heading fixes the starting heading.
[[nodiscard]] bool needsHeadingAlignment(const RunSetup& setup, bool hasMag);

/// heading@1m (cli.md "process"), one implementation for every front end:
/// epochs are held until each estimator has moved 1 m from its start (at most
/// kHoldSeconds), then each estimator's track is rotated about its start so
/// its first metre points where the truth's first metre does, and released.
class HeadingAligner {
 public:
  static constexpr double kHoldSeconds = 120.0;
  HeadingAligner(bool enabled, const std::vector<TruthPoint>* truth);
  void push(const NavEpoch& e, std::vector<NavEpoch>& out);
  void push(const std::vector<NavEpoch>& in, std::vector<NavEpoch>& out) {
    for (const auto& e : in) push(e, out);
  }
  /// End of stream: releases what is held (rotated where the 1 m was reached).
  void finish(std::vector<NavEpoch>& out);
  /// True once the tracks are (being) rotated.
  [[nodiscard]] bool applied() const { return m_enabled && m_decided; }

 private:
  void decide();
  void rotate(NavEpoch& e) const;
  bool m_enabled;
  const std::vector<TruthPoint>* m_truth;
  bool m_decided = false;
  std::vector<NavEpoch> m_held;
  std::array<std::optional<Vec3>, kEstimatorCount> m_start{};
  std::array<std::optional<Vec3>, kEstimatorCount> m_firstMetre{};
  std::array<double, kEstimatorCount> m_angle{};
};

/// What the host says of a run beside its epochs.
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
  bool headingAligned = false;       ///< heading@1m was applied

  /// What the pipeline itself reports: alignment and its counters.
  void takeFrom(const Pipeline& p) {
    alignment = p.alignment();
    irregularSteps = p.clampedSteps();
    impulsesReplaced = p.impulsesReplaced();
    counters = p.counters();
  }
};

/// The pipeline and what every front end does around it. Epochs reach the
/// sink in order, already heading-aligned.
///  - A recorded walk (runRecorded): the whole walk is denoised offline (the
///    live prefilter's delay is for streams), then pushed in blocks with the
///    sink on a second thread (BatchHandoff): what `process` and the window's
///    Open and re-run do.
///  - A stream (push/finish): samples are held until the nominal rate is
///    known (announced, or kRateProbeSamples), the pipeline's own live
///    prefilter runs; what a live link and the re-run of a live walk do.
class RunHost {
 public:
  using Sink = std::function<void(const std::vector<NavEpoch>&)>;
  /// Asked every block with the samples done; false stops the run.
  using Progress = std::function<bool(std::size_t done, std::size_t total)>;

  RunHost(RunSetup setup, Sink sink);
  ~RunHost();
  RunHost(const RunHost&) = delete;
  RunHost& operator=(const RunHost&) = delete;

  /// Appends samples [from, to) of a stored walk to `out`.
  using Fetch = std::function<void(std::size_t from, std::size_t to, std::vector<ImuSample>& out)>;

  /// A whole recorded walk. `rateHz` <= 0: nominalRateHz. Returns false when
  /// `progress` stopped it (the sink then has a prefix of the epochs).
  bool runRecorded(std::span<const ImuSample> samples, double rateHz, bool hasMag,
                   const Progress& progress = {});
  /// The same over `count` samples fetched block by block (the window's
  /// compact store: no second copy of the walk unless the prefilter needs one).
  bool runRecorded(std::size_t count, const Fetch& fetch, double rateHz, bool hasMag,
                   const Progress& progress = {});

  /// A stream: the next samples as they come. `announcedRateHz` > 0 once the
  /// module said its rate.
  void push(std::span<const ImuSample> samples, double announcedRateHz = 0.0);
  /// push() over `count` stored samples, block by block (a live walk run again).
  void pushStored(std::size_t count, const Fetch& fetch, double announcedRateHz);
  /// End of the stream: the held and last epochs go out.
  void finish(double announcedRateHz = 0.0);

  [[nodiscard]] bool started() const { return m_pipeline != nullptr; }
  [[nodiscard]] double rateHz() const { return m_rateHz; }
  [[nodiscard]] const RunSetup& setup() const { return m_setup; }
  [[nodiscard]] const StartPose& start() const { return m_start; }
  /// Pipeline counters, alignment; samples, duration and processing time.
  [[nodiscard]] RunStats stats() const;
  [[nodiscard]] bool headingAligned() const { return m_aligner.applied(); }
  [[nodiscard]] RunCounters counters() const;
  [[nodiscard]] Alignment alignment() const;

 private:
  void begin(double rateHz, bool hasMag);
  void deliver(std::vector<NavEpoch>& epochs);
  void tally(std::span<const ImuSample> samples);

  RunSetup m_setup;
  Sink m_sink;
  std::unique_ptr<Pipeline> m_pipeline;
  HeadingAligner m_aligner;
  StartPose m_start;
  std::vector<ImuSample> m_held;
  std::vector<NavEpoch> m_epochs;
  std::vector<NavEpoch> m_aligned;
  double m_rateHz = 0.0;
  std::size_t m_samples = 0;
  double m_firstT = 0.0;
  double m_lastT = 0.0;
  double m_busySeconds = 0.0;
  bool m_finished = false;
};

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

/// Runs a whole recorded walk (RunHost::runRecorded) into a collector: what
/// `process` does. With `keepEpochs` the collector also keeps the epochs.
[[nodiscard]] RunCollector runLog(const io::WalkLog& log, const RunSetup& setup, RunStats& stats,
                                  bool keepEpochs = false);

/// The `footnav-metrics/1` object of cli.md.
[[nodiscard]] nlohmann::json metricsJson(const RunCollector& run, const RunSetup& setup,
                                         const RunStats& stats);

/// The `# key: value` lines of an exported track (log-format.md section 4),
/// the same for `process --out` and every export of the window.
[[nodiscard]] Metadata trackComments(const std::string& logName, const std::string& filter,
                                     const PipelineConfig& config, const std::string& configSource,
                                     bool headingAligned, const std::string& plan = {});
[[nodiscard]] Metadata trackComments(const RunSetup& setup, const std::string& filter,
                                     bool headingAligned);

/// A window's walk run again by the run host, at full precision, for its
/// exports: the tracks, metrics and stance intervals `process` would give.
struct WalkRun {
  RunSetup setup;
  std::unique_ptr<RunCollector> run;
  RunStats stats;
};
/// Runs the walk's samples so far with its current run's parameters (a file:
/// as `process` does; a live walk: as a stream, as it ran). Any thread: reads
/// the append-only stores below the sizes seen on entry. Null run without a run.
/// With `map` (the window's plan), the map estimator runs too, from its start
/// or the truth's first row (mapStartFromTruth), as `process --plan` does.
[[nodiscard]] WalkRun runWalkAgain(const Walk& walk, const MapSetup* map = nullptr);

/// Writes DIR/track_<filter>.csv (and track_map.csv) and DIR/zupt.csv. Throws std::runtime_error.
void writeOutputs(const std::string& dir, const RunCollector& run, const RunSetup& setup,
                  bool headingAligned);

}  // namespace footnav::app
