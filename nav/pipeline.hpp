// One sample in, NavEpochs out: alignment, attitude fusion, ZUPT detector and
// the three estimators (INS, KF, OEKF) side by side on the same sample.
// Deterministic: the same samples and config give the same epochs, in the
// window, in the CLI and in the tests. No threads, files or Qt here.
#pragma once

#include "nav/config.hpp"
#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace footnav {

enum class EstimatorId : int { Ins = 0, Kf = 1, Oekf = 2 };
inline constexpr std::size_t kEstimatorCount = 3;
[[nodiscard]] const char* estimatorName(EstimatorId id);  // "ins", "kf", "oekf"

/// The detector's per-sample statistics, kept so a window can plot them.
struct DetectorStats {
  float accNorm = 0;      ///< |f|, m/s^2
  float accVar = 0;       ///< windowed variance of |f|, (m/s^2)^2
  float gyroNorm = 0;     ///< |w|, rad/s
  float shoe = 0;         ///< SHOE test statistic T
  float stat = 0;         ///< detector statistic s (max of the scaled conditions; < tau: stance)
  float threshold = 1;    ///< tau in use (1 = the fixed thresholds; adapted or watchdog-raised)
  bool watchdog = false;  ///< the watchdog raised tau at this sample
  bool c1 = false, c2 = false, c3 = false;  ///< the multi-condition detector's conditions
  bool raw = false;     ///< detector decision before median filter / minimum length
  bool stance = false;  ///< final decision used by the filters
};

struct EstimatorState {
  Vec3 p = Vec3::Zero();      ///< ENU position, m
  Vec3 v = Vec3::Zero();      ///< ENU velocity, m/s
  Quat q = Quat::Identity();  ///< body to nav
  Vec3 ba = Vec3::Zero();     ///< accelerometer bias, m/s^2
  Vec3 bg = Vec3::Zero();     ///< gyro bias, rad/s
};

/// What a filter did at this sample (for plots of the internals).
struct UpdateInfo {
  bool updated = false;            ///< a ZUPT measurement update ran
  Vec3 innovation = Vec3::Zero();  ///< v_k (zero-velocity part), m/s
  Vec3 weights = Vec3::Ones();     ///< activation weights f_i (1 = normal)
  double fading = 1.0;             ///< strong-tracking factor mu_k
  Vec3 rDiag = Vec3::Zero();       ///< R diagonal in use, (m/s)^2
  bool outlier = false;
  bool diverged = false;
  bool headingAided = false;  ///< a magnetometer heading update ran
  bool sliding = false;       ///< OEKF: coasting through a foot slide, no ZUPT (slide test)
  double nis = 0.0;           ///< normalised innovation squared
};

struct NavEpoch {
  double t = 0.0;
  DetectorStats detector;
  Quat fusion = Quat::Identity();  ///< complementary-filter attitude
  std::array<EstimatorState, kEstimatorCount> est;
  std::array<UpdateInfo, kEstimatorCount> info;
  bool dtClamped = false;  ///< dt outside [0.5, 2] x nominal
  /// In a gap of the data or after it, before the next stance: the
  /// estimators hold their state (nothing integrated); the track breaks
  /// before the next epoch without this flag.
  bool gap = false;
};

/// What the pipeline did about gaps and stance detection over a run.
struct RunCounters {
  std::size_t gaps = 0;             ///< steps longer than PipelineConfig::gapSeconds
  double gapSeconds = 0.0;          ///< their total length, s
  double longestGapSeconds = 0.0;   ///< s
  double heldSeconds = 0.0;         ///< s held after gaps until a stance (gaps included)
  std::size_t watchdogActions = 0;  ///< DetectorConfig::watchdog raises
  double longestNoStanceSeconds = 0.0;
  /// Headings the KF / OEKF took back after refusing every one for
  /// MagAidingConfig::recoverySeconds (indexed by EstimatorId; INS: 0).
  std::array<std::size_t, kEstimatorCount> headingRecoveries{};
};

/// Result of the initial alignment (1.3).
struct Alignment {
  bool done = false;
  double seconds = 0.0;  ///< still time averaged
  std::size_t samples = 0;
  Quat q = Quat::Identity();
  Vec3 gyroBias = Vec3::Zero();
  double headingDeg = 0.0;
  std::string headingSource;  ///< "magnetometer", "given", "none"
  double magFieldUt = 0.0;    ///< reference |m| (0 without magnetometer)
  double magDipDeg = 0.0;     ///< reference dip
};

struct StartPose {
  Vec3 position = Vec3::Zero();
  std::optional<double> headingDeg;  ///< overrides the magnetometer when set
};

class Pipeline {
 public:
  Pipeline(const PipelineConfig& cfg, const StartPose& start, double nominalRateHz);
  ~Pipeline();
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  /// Feeds one sample; appends the epochs that became final (the detector
  /// looks ahead a few samples, alignment waits for the still start).
  void push(const ImuSample& s, std::vector<NavEpoch>& out);
  /// push() for each sample of a block, with the same epochs bit for bit.
  /// Over a long enough block the KF runs on a second thread while this one
  /// runs the OEKF (the two are independent given the detector and fusion
  /// outputs), unless setParallel(false).
  void push(std::span<const ImuSample> samples, std::vector<NavEpoch>& out);
  /// End of stream: flushes every sample still held.
  void finish(std::vector<NavEpoch>& out);

  /// Whether a block push may use a second thread (default: when the machine
  /// has more than one core). Results never depend on it.
  void setParallel(bool on);

  [[nodiscard]] const PipelineConfig& config() const;
  [[nodiscard]] const Alignment& alignment() const;
  /// Samples held back by the detector's look-ahead once aligned.
  [[nodiscard]] std::size_t latencySamples() const;
  [[nodiscard]] std::size_t clampedSteps() const;
  /// Samples the impulse rejection replaced (PipelineConfig::impulse).
  [[nodiscard]] std::size_t impulsesReplaced() const;
  /// Gaps bridged, the stance watchdog's actions, the longest stretch without stance.
  [[nodiscard]] RunCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace footnav
