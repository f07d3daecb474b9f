// The three estimators of the seed paper's Table 4, each its own class,
// run side by side on every sample:
//   INS  - mechanization with the fusion attitude and ZUPT velocity reset only;
//   KF   - the fixed-R 15-state ZUPT error-state filter (2.3-2.5);
//   OEKF - the KF plus simplified Sage-Husa R (5), the innovation-orthogonality
//          outlier test with activation weights (6), the covariance-matching
//          divergence test and strong-tracking fading factor (7), in the flow
//          of section 8.
#pragma once

#include "nav/config.hpp"
#include "nav/filters/error_state.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace footnav {

/// Everything an estimator sees at one sample besides the sample itself.
struct StepContext {
  bool stance = false;
  std::size_t stanceSamples = 0;  ///< samples since this stance began (0 = first)
  /// Samples of the walker's recent stances: the median of the last five
  /// (0 until five have ended).
  std::size_t recentStanceSamples = 0;
  Quat fusionBefore = Quat::Identity();  ///< fusion attitude before this sample
  Quat fusionAfter = Quat::Identity();   ///< and after it
};

/// How an estimator resumes at the first stance after a gap in the data
/// (PipelineConfig::gapSeconds): nothing was integrated across it.
struct GapResume {
  double t = 0.0;           ///< s, the first stance sample after the gap
  Vec3 up = Vec3::UnitZ();  ///< body-frame "up" from this stance's specific force
  /// rad, how far the foot turned over the gap, from the magnetometer (0
  /// without one): the walking direction is taken to have turned half of it
  /// by the middle of the gap.
  double turn = 0.0;
  /// The resume sample's magnetometer reading, body frame, uT, where it
  /// passed the field and dip gates (NaN otherwise): the KF and OEKF take
  /// their own turn from it against their own attitude.
  Vec3 mag = Vec3::Constant(kNaN);
  double declinationRad = 0.0;
  double speedSigma = 0.3;    ///< m/s
  double yawRateSigma = 0.2;  ///< rad/s
};

/// The attitude after a gap: roll and pitch from the stance's specific
/// force, yaw kept from before it.
[[nodiscard]] Quat relevelKeepingYaw(const Quat& before, const Vec3& upBody);

/// Starting point shared by the estimators.
struct EstimatorInit {
  Alignment alignment;
  Vec3 position = Vec3::Zero();
  double rateHz = 100.0;
  double gravity = kStandardGravity;
  double declinationRad = 0.0;
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  virtual void reset(const EstimatorInit& init) = 0;
  virtual void step(const ImuSample& s, double dt, const StepContext& ctx) = 0;
  /// Resumes after a gap (GapResume); the next step() is this stance's.
  virtual void resumeAfterGap(const GapResume& g) = 0;
  [[nodiscard]] virtual const EstimatorState& state() const = 0;
  [[nodiscard]] const UpdateInfo& info() const { return m_info; }

 protected:
  /// Keeps the stance history resumeAfterGap() needs; each step() calls it.
  void noteStance(const ImuSample& s, const StepContext& ctx);
  /// Where the foot stands at `t` after a gap: the last stance's position
  /// plus the walking velocity of the strides before it times the time
  /// since; and that time.
  [[nodiscard]] Vec3 resumePosition(double t, double turn, double& seconds) const;
  void clearStanceHistory();

  UpdateInfo m_info;

 private:
  struct Anchor {
    double t;
    Vec3 p;
  };
  std::vector<Anchor> m_anchors;  ///< stance starts of the last few seconds
  bool m_haveStance = false;
  double m_lastStanceT = 0.0;
  Vec3 m_lastStanceP = Vec3::Zero();
};

class InsEstimator final : public Estimator {
 public:
  explicit InsEstimator(double gravity) : m_gravity(gravity) {}
  void reset(const EstimatorInit& init) override;
  void step(const ImuSample& s, double dt, const StepContext& ctx) override;
  void resumeAfterGap(const GapResume& g) override;
  [[nodiscard]] const EstimatorState& state() const override { return m_x; }

 private:
  double m_gravity;
  EstimatorState m_x;
};

class KfEstimator : public Estimator {
 public:
  KfEstimator(const KfConfig& kf, const MagAidingConfig& mag, double gravity);
  void reset(const EstimatorInit& init) override;
  void step(const ImuSample& s, double dt, const StepContext& ctx) override;
  void resumeAfterGap(const GapResume& g) override;
  [[nodiscard]] const EstimatorState& state() const override { return m_core.state(); }
  [[nodiscard]] const ErrorStateCore& core() const { return m_core; }
  /// Headings taken back after MagAidingConfig::recoverySeconds of refusals.
  [[nodiscard]] std::size_t headingRecoveries() const { return m_recoveries; }

 protected:
  /// The zero-velocity update (and stance pseudo-measurements) of one sample.
  virtual void zuptUpdate(const ImuSample& s, const StepContext& ctx);
  void headingUpdate(const ImuSample& s, const StepContext& ctx);
  void stancePseudoMeasurements(const ImuSample& s, const StepContext& ctx);
  /// What the zero-velocity and position updates leave alone (KfConfig::headingConsider).
  [[nodiscard]] ConsiderSet considerSet() const;

  KfConfig m_kf;
  MagAidingConfig m_mag;
  double m_gravity;
  double m_rateHz = 100.0;
  double m_declination = 0.0;
  double m_magRef = 0.0;
  double m_dipRefDeg = 0.0;
  ErrorStateCore m_core;
  Vec3 m_holdPosition = Vec3::Zero();
  std::size_t m_zaruEvery = 1;  ///< samples averaged into one ZARU update
  std::size_t m_zaruCount = 0;
  Vec3 m_zaruSum = Vec3::Zero();
  // Heading recovery (MagAidingConfig::recoverySeconds).
  static constexpr int kRecoveryUpdates = 10;  ///< refusals needed, at least
  bool m_refusing = false;                     ///< every heading since m_refusedSince refused
  double m_refusedSince = 0.0;
  int m_refusedCount = 0;
  std::size_t m_recoveries = 0;
};

class OekfEstimator final : public KfEstimator {
 public:
  OekfEstimator(const KfConfig& kf, const OekfConfig& oekf, const MagAidingConfig& mag,
                double gravity);
  void reset(const EstimatorInit& init) override;
  void step(const ImuSample& s, double dt, const StepContext& ctx) override;
  void resumeAfterGap(const GapResume& g) override;
  [[nodiscard]] const Mat3& measurementNoise() const { return m_r; }

 protected:
  void zuptUpdate(const ImuSample& s, const StepContext& ctx) override;

 private:
  /// The slide test (OekfConfig::slideTest) before this stance sample's
  /// updates: true when the sample coasts (no update).
  bool slideTest(const ImuSample& s, double dt, const StepContext& ctx);
  /// Both rollback points at this sample, the window empty; `prevV` is the
  /// innovation the next one's jump is measured from.
  void restartSlideTest(const Vec3& prevV);

  OekfConfig m_oekf;
  // Slide test (see slideTest()): the innovations of the last n updates, and
  // two rollback points at most 2n samples old with the samples since the
  // older one, to re-run when the window is called a slide.
  struct Slide {
    std::size_t updates = 0;   ///< updates of this stance in the window test
    Vec3 sumV = Vec3::Zero();  ///< sum of the window's innovations
    Vec3 sumS = Vec3::Zero();  ///< and of their S_ii
    Vec3 prevV = Vec3::Zero();
    bool coasting = false;
    std::size_t coasted = 0;       ///< samples coasted
    std::size_t still = 0;         ///< consecutive coasted samples without acceleration
    Vec3 gate = Vec3::Zero();      ///< kappa sqrt(S_ii) when the slide began
    std::size_t sinceNewer = 0;    ///< samples since the newer rollback point
    std::size_t olderToNewer = 0;  ///< samples from the older point to the newer
  } m_slide;
  struct WindowEntry {
    Vec3 v;
    Vec3 s;
    bool moving;
    bool jump;
  };
  std::vector<WindowEntry> m_window;           ///< ring of the last n updates
  std::array<ErrorStateCore, 2> m_slidePoint;  ///< the older and the newer rollback point
  int m_slideNewer = 0;                        ///< index of the newer
  std::vector<std::pair<ImuSample, double>> m_slideSamples;  ///< since the older point
  std::size_t m_slideOnset = 3;                              ///< n
  double m_lastSlideT = -1e300;                              ///< s, when the last slide was called
  std::size_t m_slideMax = 40;
  Mat3 m_r = Mat3::Identity();  ///< R_{k-1}, adapted by Sage-Husa
  Mat3 m_v = Mat3::Zero();      ///< V_k, recursive innovation covariance (7.2)
  bool m_haveV = false;
  std::size_t m_kR = 0;  ///< Sage-Husa update counter k_R
};

}  // namespace footnav
