// The map estimator in the window (issue 14): the worker's stage that runs
// map::MapFilter over a run's epochs (on the worker's threads, never the GUI
// thread) and writes app::MapTrack records into the Run; and the walk's start
// pose on the plan, saved beside the walk (WALK.footnav-start.json).
//
// The stage is fed the pipeline's NavEpochs exactly as the CLI's RunCollector
// is (before the window's heading@1m alignment), so a file walk gives the
// bytes `footnav-cli process --plan` writes (tests/ui/tst_map_window.cpp).
#pragma once

#include "app/map_track.hpp"
#include "nav/io/log_io.hpp"
#include "nav/map/map_filter.hpp"
#include "nav/pipeline.hpp"

#include <QString>

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

namespace footnav::app {

class Run;
class Walk;

/// What the worker needs to run the map estimator. Copied into the worker
/// (the wall grid is shared and never changed once built).
struct MapSetup {
  std::shared_ptr<const map::WallGrid> walls;  ///< null: no map estimator
  std::optional<map::MapStart> start;  ///< none: the truth's first row when it has a yaw, else off
  map::MapConfig config;
  std::string planName;  ///< the plan's path as given, for the map track's and metrics' records
  [[nodiscard]] bool enabled() const { return walls != nullptr && !walls->empty(); }
};

class MapStage {
 public:
  /// The stage for `run`, or nullptr when the setup is off or no start pose
  /// is known. A file walk keeps the particles' ancestry for the smoothed
  /// track; a live one does not (memory stays bounded). A walk whose truth
  /// repeats (the demo's loop, Walk::truthPeriod) starts the filter again at
  /// the start pose each period.
  [[nodiscard]] static std::unique_ptr<MapStage> make(const MapSetup& setup, const Walk& walk,
                                                      const std::shared_ptr<Run>& run);

  MapStage(std::shared_ptr<const map::WallGrid> walls, const map::MapConfig& cfg,
           const map::MapStart& start, std::shared_ptr<MapTrack> out, double restartPeriod = 0.0);

  void push(const NavEpoch& e);
  void push(const std::vector<NavEpoch>& epochs) {
    for (const NavEpoch& e : epochs) push(e);
  }
  /// End of the walk: the last stride; with `smooth` the forward-backward
  /// track goes into MapTrack::smoothed (as the CLI's RunCollector::close).
  void finish(bool smooth);

  [[nodiscard]] const map::MapFilter& filter() const { return *m_filter; }

 private:
  void publish(double t);

  std::shared_ptr<const map::WallGrid> m_walls;
  map::MapConfig m_cfg;
  map::MapStart m_start;
  std::shared_ptr<MapTrack> m_out;
  std::unique_ptr<map::MapFilter> m_filter;
  std::vector<map::MapPoint> m_points;
  double m_period = 0.0;
  double m_t0 = 0.0;
  long long m_segment = 0;
  bool m_first = true;
  std::size_t m_reinitsBefore = 0;  ///< of the filters before a restart
  std::size_t m_lastReinits = 0;
  std::size_t m_lastStrides = 0;
  double m_lastReinitT = 0.0;
  std::chrono::steady_clock::time_point m_lastPublish{};
};

/// A map record as a track row (log-format.md section 4; as the CLI writes it).
[[nodiscard]] io::TrackRow toTrackRow(const MapRec& r);

/// "walk.csv" -> "walk.csv.footnav-start.json".
[[nodiscard]] QString startPosePath(const QString& walkPath);
/// The start pose saved beside the walk; nullopt when there is none (error
/// empty) or it cannot be read (error names the file and the key).
[[nodiscard]] std::optional<map::MapStart> readStartPose(const QString& walkPath, QString* error);
/// Saves the start pose (plan local metres and degrees, the plan's file name
/// and the wall threshold, so `footnav-cli process --plan --start` can repeat it).
bool writeStartPose(const QString& walkPath, const map::MapStart& start, const QString& planPath,
                    int wallThreshold, QString* error);

}  // namespace footnav::app
