// The "map" estimator (issue 14): a particle filter that holds a foot track
// on the floor plan. A post-stage of the pipeline: it reads only the public
// NavEpoch fields (one estimator's position and attitude, MapConfig::source,
// and the detector's final stance flag) and never changes the pipeline.
// Below, "the source" is that estimator (the INS by default, or the OEKF).
//
// Motion model, once per stride (a stance end: the last stance epoch before
// the foot lifts): the source's horizontal displacement d since the previous
// stance end, turned by each particle's heading offset psi (source frame ->
// plan frame) and scaled by its stride scale s, with noise on length and
// heading. psi drifts with a per-particle rate omega (a random walk: what is
// left of the gyro bias), s with a slow random walk.
// Measurement: the plan. A step that touches a wall cell kills the particle.
// Systematic resampling when fewer than half are alive; when all die, the
// stride is tried again with three times the noise, and if that fails too
// the cloud is re-initialised around the last estimate with a wider spread
// (counted). Deterministic: own seeded generator (sim::Rng), a fixed seed and
// the same epochs give the same bytes.
//
// Output: a per-epoch position (the cloud's mean at the last stride plus the
// source's motion since, turned and scaled by the mean psi and s), a spread
// (confidence), counters; offline, smoothedTrack() traces the particles'
// ancestry back from the end (docs/algorithms.md "Map matching").
#pragma once

#include "nav/map/wall_grid.hpp"
#include "nav/pipeline.hpp"
#include "nav/sim/random.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace footnav::map {

struct MapConfig {
  /// The estimator whose strides drive the particles: the OEKF, which
  /// estimates the gyro bias itself (since the seventh session its bias
  /// random walk is a consumer part's, so the estimate follows a warming
  /// gyro). Until then it was the INS, whose heading drifts with the bias
  /// alone and which the particles' drift state (startDriftSigmaDegS,
  /// driftNoiseDegSPerSqrtS; 0.02 and 0.01 for the INS) followed
  /// (docs/decisions.md "Map matching").
  EstimatorId source = EstimatorId::Oekf;
  int particles = 1000;
  std::uint64_t seed = 1;
  double startPositionSigmaM = 0.15;    ///< spread of the start position
  double startHeadingSigmaDeg = 2.0;    ///< spread of the start heading
  double startScaleSigma = 0.01;        ///< stride scale, relative
  double startDriftSigmaDegS = 0.0;     ///< heading-drift rate, deg/s (0: the source drifts not)
  double headingNoiseDegSqrtS = 0.5;    ///< heading random walk, deg/sqrt(s)
  double headingNoisePerTurn = 0.02;    ///< extra heading std per radian the OEKF turned
  double driftNoiseDegSPerSqrtS = 0.0;  ///< random walk of the drift rate, deg/s/sqrt(s)
  double lengthNoise = 0.02;            ///< relative std of each stride's length
  double scaleNoise = 0.001;            ///< random walk of the stride scale per stride
  double positionNoiseM = 0.02;         ///< isotropic std added to each stride
  double resampleBelow = 0.5;           ///< resample when alive / N falls below this
  double recoveryNoiseFactor = 3.0;     ///< noise gain of the retry when all died
  double reinitPositionSigmaM = 1.0;    ///< re-initialisation spread around the estimate
  double reinitHeadingSigmaDeg = 10.0;
  bool keepHistory = true;  ///< keep the ancestry for smoothedTrack() (offline, replay)

  /// The defaults for following `source`: the INS's heading drifts with the
  /// gyro bias, which the drift state follows (0.02 deg/s, 0.01
  /// deg/s/sqrt(s)); the OEKF estimates the bias itself (drift state off).
  [[nodiscard]] static MapConfig following(EstimatorId source) {
    MapConfig c;
    c.source = source;
    if (source == EstimatorId::Ins) {
      c.startDriftSigmaDegS = 0.02;
      c.driftNoiseDegSPerSqrtS = 0.01;
    }
    return c;
  }
};

/// Where the walk starts on the plan (cli `--start X,Y,YAW_DEG`).
struct MapStart {
  Vec2 position = Vec2::Zero();  ///< plan local metres
  double yawDeg = 0.0;           ///< walking direction, CCW from local +x (east)
};

struct Particle {
  double x = 0.0;
  double y = 0.0;
  double psi = 0.0;    ///< rad, OEKF frame -> plan frame
  double omega = 0.0;  ///< rad/s, drift rate of psi
  double scale = 1.0;  ///< stride scale
  bool alive = true;
};

/// One epoch of the map track.
struct MapPoint {
  double t = 0.0;
  Vec2 p = Vec2::Zero();  ///< plan local metres
  double z = 0.0;         ///< the source's height, m
  double yaw = 0.0;       ///< rad, the foot's heading on the plan
  double spread = 0.0;    ///< m, RMS distance of the live particles from their mean
};

struct MapStats {
  std::size_t strides = 0;
  std::size_t resamplings = 0;
  std::size_t recoveries = 0;  ///< strides that every particle failed once, kept by the retry
  std::size_t reinits = 0;     ///< strides after which the cloud was re-initialised
  std::size_t alive = 0;       ///< particles alive after the last stride
  double spread = 0.0;         ///< m, after the last stride
};

class MapFilter {
 public:
  MapFilter(std::shared_ptr<const WallGrid> walls, const MapConfig& cfg, const MapStart& start);

  /// Feeds one epoch; appends its map point (no delay: the point of an epoch
  /// inside a stride is dead-reckoned from the last stride's estimate).
  void push(const NavEpoch& e, std::vector<MapPoint>& out);
  /// The map point of each epoch in `epochs`.
  void push(const std::vector<NavEpoch>& epochs, std::vector<MapPoint>& out);
  /// End of the walk: a stance still open is the last stride's end (the
  /// final swing is checked against the walls too).
  void finish();

  [[nodiscard]] const MapStats& stats() const { return m_stats; }
  [[nodiscard]] const std::vector<Particle>& particles() const { return m_particles; }
  [[nodiscard]] const MapConfig& config() const { return m_cfg; }
  /// True when the last stride re-initialised the cloud (the walk was lost).
  [[nodiscard]] bool lostAtLastStride() const { return m_lostAtLast; }
  [[nodiscard]] std::size_t epochs() const { return m_epochs.size(); }

  /// The best track of the whole walk so far (needs keepHistory): at each
  /// stance point the mean of the final live particles' ancestors (their
  /// genealogy: the forward-backward estimate), except where a stride of that
  /// mean would touch a wall, where the ancestral line of the final particle
  /// closest to the mean is used; stance points joined by the source's motion
  /// between them (a similarity fitted to both ends). One point per epoch.
  [[nodiscard]] std::vector<MapPoint> smoothedTrack() const;

 private:
  struct EpochRef {
    double t = 0.0;
    double x = 0.0, y = 0.0;  ///< source position
    float z = 0.0F;
    float yaw = 0.0F;  ///< source yaw, rad
    float spread = 0.0F;
  };
  struct Generation {
    std::vector<float> x, y;
    std::vector<std::uint32_t> parent;  ///< index into the previous generation
    std::size_t epoch = 0;              ///< epoch index of this stance point
  };

  void initialise(const Vec2& p, double psi, double posSigma, double psiSigma, bool full);
  void stride(const Vec2& d, double dt, double dyaw);
  /// A stride ends at the previous epoch (the last of a stance).
  void endStrideAtPrevious();
  bool propagate(const Vec2& d, double dt, double dyaw, double gain);
  void resample();
  void updateEstimate();
  void record(std::size_t epoch);
  [[nodiscard]] MapPoint pointAt(const NavEpoch& e) const;
  [[nodiscard]] Vec2 sourceXY(const NavEpoch& e) const;  ///< the source's horizontal position
  [[nodiscard]] double sourceYaw(const NavEpoch& e) const;

  std::shared_ptr<const WallGrid> m_walls;
  MapConfig m_cfg;
  MapStart m_start;
  sim::Rng m_rng;
  std::vector<Particle> m_particles;
  std::vector<Particle> m_before;  ///< the cloud before the current stride (retry)
  std::vector<std::uint32_t> m_parent;
  std::vector<std::uint32_t> m_index;
  MapStats m_stats;
  bool m_started = false;
  bool m_prevStance = false;
  bool m_lostAtLast = false;
  Vec2 m_lastSource = Vec2::Zero();  ///< source position at the last stance point
  double m_lastYaw = 0.0;
  double m_lastT = 0.0;
  NavEpoch m_prevEpoch;
  // the estimate at the last stance point
  Vec2 m_mean = Vec2::Zero();
  double m_meanPsi = 0.0;
  double m_meanScale = 1.0;
  std::vector<EpochRef> m_epochs;
  std::vector<Generation> m_generations;
};

}  // namespace footnav::map
