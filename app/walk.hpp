// Everything one walk produced (architecture.md, "Walk"): samples, the epochs
// of each processing run, ZUPT intervals, errors against the reference,
// receiver counters and metadata. Samples and epochs are stored compactly
// (float where precision allows, double for time) in append-only chunks, so
// the worker appends while the GUI reads without copying or per-sample locks.
// A re-run with new parameters makes a new Run for the same samples.
#pragma once

#include "app/chunked_store.hpp"
#include "app/map_track.hpp"
#include "nav/config.hpp"
#include "nav/io/log_io.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <QString>

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace footnav::app {

/// One IMU sample, 80 bytes (ImuSample is 96): the values exactly as read,
/// in double, so every run over the walk (the first, a re-run, an export)
/// gives the pipeline the samples `footnav-cli process` gives it (issue 13).
struct SampleRec {
  double t = 0.0;               ///< s, module clock from walk start
  std::array<double, 3> acc{};  ///< m/s^2
  std::array<double, 3> gyr{};  ///< rad/s
  std::array<double, 3> mag{};  ///< uT, NaN without a reading
};

/// One estimator's state at an epoch: position, velocity, attitude (32 bytes).
struct EstRec {
  std::array<float, 3> p{};           ///< ENU m
  std::array<std::int16_t, 3> vMm{};  ///< ENU velocity, mm/s (a foot stays far below 32 m/s)
  std::array<float, 3> rpyDeg{};      ///< roll, pitch, yaw (z-y-x), deg

  [[nodiscard]] Vec3 velocity() const { return Vec3(vMm[0], vMm[1], vMm[2]) * 1e-3; }
  void setVelocity(const Vec3& v);
};

/// Detector flag bits of EpochRec::flags.
enum EpochFlag : std::uint16_t {
  kFlagC1 = 1u << 0,
  kFlagC2 = 1u << 1,
  kFlagC3 = 1u << 2,
  kFlagRaw = 1u << 3,
  kFlagStance = 1u << 4,
  kFlagDtClamped = 1u << 5,
  kFlagOekfUpdated = 1u << 6,
  kFlagOekfOutlier = 1u << 7,
  kFlagOekfDiverged = 1u << 8,
  kFlagKfUpdated = 1u << 9,
  kFlagOekfSliding = 1u << 10,  ///< coasting through a foot slide (no ZUPT, weights 0)
  kFlagGap = 1u << 11,          ///< in or after a data gap, state held (NavEpoch::gap)
};

/// One pipeline epoch, compact (176 bytes; NavEpoch is about 800).
struct EpochRec {
  double t = 0.0;
  std::array<EstRec, kEstimatorCount> est{};
  std::array<float, 3> fusionRpyDeg{};
  float accNorm = 0;                   ///< |f|, m/s^2
  float accVar = 0;                    ///< windowed variance of |f|
  float gyroNorm = 0;                  ///< |w|, rad/s
  float shoe = 0;                      ///< SHOE statistic
  float detThreshold = 1;              ///< detector tau (1: fixed thresholds; DetectorStats)
  std::array<float, 3> oekfWeights{};  ///< activation weights f_i (algorithms.md 6.3)
  float oekfFading = 1;                ///< strong-tracking factor mu_k (7.2)
  std::array<float, 3> oekfRDiag{};    ///< R diagonal, (m/s)^2 (5.2)
  float oekfNis = 0;
  std::uint16_t flags = 0;

  [[nodiscard]] bool has(EpochFlag f) const { return (flags & f) != 0; }
};

/// East/north error of each estimator against the reference at an epoch (m).
struct ErrorRec {
  double t = 0.0;
  std::array<std::array<float, 2>, kEstimatorCount> en{};
};

/// A stance interval and the epochs that span it.
struct StanceRec {
  double t0 = 0.0;
  double t1 = 0.0;
  std::uint32_t first = 0;  ///< epoch index of the first stance epoch
  std::uint32_t last = 0;   ///< epoch index of the last stance epoch
};

/// Table 4 metrics of one estimator and axis (algorithms.md 11.1).
struct AxisMetrics {
  double minM = 0, maxM = 0, rmseM = 0;
  double residualPct = 0, confidencePct = 0;  ///< NRMSE and 100 - NRMSE (11.1, [I-15])
};

struct EstimatorMetrics {
  bool valid = false;
  AxisMetrics east, north;
  double rmse2dM = 0, max2dM = 0, finalM = 0, finalPctDistance = 0;
  double cep50M = 0, cep95M = 0;
  double distanceM = 0;                 ///< length of the estimated track
  std::vector<double> checkpointDistM;  ///< each checkpoint's distance to the track
};

struct RunSummary {
  std::array<EstimatorMetrics, kEstimatorCount> est{};
  QString reference;  ///< "truth", "checkpoints" or empty
  QString aligned;    ///< "heading@1m" when tracks were rotated to the truth
};

/// One processing run over a walk's samples: the pipeline's epochs with the
/// configuration that made them.
class Run {
 public:
  explicit Run(const PipelineConfig& cfg) : m_config(cfg) {}

  [[nodiscard]] const PipelineConfig& config() const { return m_config; }
  ChunkedStore<EpochRec> epochs;
  ChunkedStore<ErrorRec> errors;  ///< parallel to epochs when a timed reference exists
  ChunkedStore<StanceRec> stances;
  MapTrack map;  ///< the map estimator's track (issue 14, app/map_stage.hpp), when it runs

  /// Summary: written by the worker at a few Hz, read by the GUI; small, so a mutex.
  void setSummary(RunSummary s);
  [[nodiscard]] RunSummary summary() const;
  void setAlignment(const Alignment& a);
  [[nodiscard]] Alignment alignment() const;
  /// True once the run saw the whole walk (file) or the source closed.
  std::atomic<bool> complete{false};

  [[nodiscard]] std::size_t bytes() const {
    return epochs.bytes() + errors.bytes() + stances.bytes() + map.bytes();
  }

 private:
  PipelineConfig m_config;
  mutable std::mutex m_mutex;
  RunSummary m_summary;
  Alignment m_alignment;
};

/// Receiver counters of a live walk (copied from the decoder at ~30 Hz).
struct ReceiverCounters {
  std::uint64_t bytes = 0, framesOk = 0, crcErrors = 0, lostSamples = 0;
  std::uint64_t rejectedSamples = 0, badTextLines = 0, bytesSkipped = 0;
};

/// Everything one walk produced. Created by the worker; immutable parts
/// (origin, reference) are set before the walk is handed to the GUI.
class Walk {
 public:
  enum class Origin { Live, File };

  Walk(Origin origin, QString name) : m_origin(origin), m_name(std::move(name)) {}

  [[nodiscard]] Origin origin() const { return m_origin; }
  [[nodiscard]] const QString& name() const { return m_name; }

  ChunkedStore<SampleRec> samples;

  // Set before the walk is published, then read-only.
  std::vector<TruthPoint> truth;
  double truthPeriod = 0.0;  ///< s; > 0: the truth repeats (the demo's looping route)
  std::vector<Checkpoint> checkpoints;
  Metadata meta;
  /// The path as opened (a file) or the link's description (live): what the
  /// run host writes as `log` in the track files, as `process` writes its LOG.
  std::string source;
  io::LogStats logStats;  ///< what the reader skipped and counted (a file), for the metrics
  double rateHz = 0.0;
  bool hasMag = false;
  StartPose start;  ///< the run host's (app/run_host.hpp startPose)

  /// The run the panels show. Replaced (never modified in place) on re-run.
  void setRun(std::shared_ptr<Run> run);
  [[nodiscard]] std::shared_ptr<Run> run() const;

  void setCounters(const ReceiverCounters& c);
  [[nodiscard]] ReceiverCounters counters() const;

  /// Host arrival time (us, steady clock) of the newest sample, for latency.
  std::atomic<std::int64_t> lastArrivalUs{0};

  [[nodiscard]] std::size_t bytes() const;
  [[nodiscard]] double duration() const;

 private:
  Origin m_origin;
  QString m_name;
  mutable std::mutex m_mutex;
  std::shared_ptr<Run> m_run;
  ReceiverCounters m_counters;
};

/// Compact conversions.
[[nodiscard]] SampleRec toRecord(const ImuSample& s);
[[nodiscard]] ImuSample toSample(const SampleRec& r);
[[nodiscard]] EpochRec toRecord(const NavEpoch& e);
/// Roll, pitch, yaw (z-y-x) in degrees of a body-to-nav quaternion.
[[nodiscard]] std::array<float, 3> rpyDeg(const Quat& q);

}  // namespace footnav::app
