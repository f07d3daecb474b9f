// What the map estimator (issue 14) leaves in a Run for the window: one
// compact record per epoch (append-only, read by the GUI without locks like
// the epochs), the smoothed track of a finished file walk beside it, and a
// small mutex-guarded snapshot of the particle cloud and the counters,
// published by app/map_stage.cpp a few times a second.
#pragma once

#include "app/chunked_store.hpp"
#include "nav/map/map_filter.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

namespace footnav::app {

/// MapRec::flags bits.
enum MapFlag : std::uint32_t {
  kMapStance = 1u << 0,   ///< the detector's final stance at this epoch
  kMapReinit = 1u << 1,   ///< every particle died at the stride that ended here: re-initialised
  kMapRestart = 1u << 2,  ///< the filter started again at the start pose (the demo's loop)
};

/// One epoch of the map track (56 bytes). Double positions: the track written
/// from these is byte-identical to `footnav-cli process --plan`'s track_map.csv.
struct MapRec {
  double t = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;  ///< plan local metres
  double yawDeg = 0.0;               ///< the foot's heading on the plan, CCW from east
  float spread = 0.0F;               ///< m, RMS distance of the live particles from their mean
  std::uint32_t alive = 0;           ///< live particles (= effective particles: 0/1 weights)
  std::uint32_t flags = 0;

  [[nodiscard]] bool has(MapFlag f) const { return (flags & f) != 0; }
};

/// The cloud and the counters at one moment (for drawing and the banner).
struct MapSnapshot {
  double t = 0.0;                               ///< epoch time of the snapshot
  std::vector<std::array<float, 2>> particles;  ///< live ones, at most a few hundred
  std::array<double, 2> mean{};
  double spread = 0.0;
  std::size_t alive = 0;
  std::size_t total = 0;  ///< particles of the filter
  std::size_t strides = 0;
  std::size_t resamplings = 0;
  std::size_t recoveries = 0;
  std::size_t reinits = 0;  ///< re-initialisations so far (losses of the walk)
  double lastReinitT = 0.0;
  map::MapStart start;  ///< the start pose the filter used
};

class MapTrack {
 public:
  ChunkedStore<MapRec> live;               ///< one per epoch, as the filter ran
  ChunkedStore<MapRec> smoothed;           ///< a finished file walk: the forward-backward track
  std::atomic<bool> active{false};         ///< the map estimator runs on this run
  std::atomic<bool> smoothedReady{false};  ///< `smoothed` is complete (parallel to `live`)

  /// The store the window shows: the smoothed one once complete, else the live one.
  [[nodiscard]] const ChunkedStore<MapRec>& best() const {
    return smoothedReady.load(std::memory_order_acquire) ? smoothed : live;
  }

  void setSnapshot(MapSnapshot s) {
    const std::lock_guard lock(m_mutex);
    m_snapshot = std::move(s);
  }
  [[nodiscard]] MapSnapshot snapshot() const {
    const std::lock_guard lock(m_mutex);
    return m_snapshot;
  }

  [[nodiscard]] std::size_t bytes() const { return live.bytes() + smoothed.bytes(); }

 private:
  mutable std::mutex m_mutex;
  MapSnapshot m_snapshot;
};

}  // namespace footnav::app
