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

#include <cstddef>

namespace footnav {

/// Everything an estimator sees at one sample besides the sample itself.
struct StepContext {
  bool stance = false;
  std::size_t stanceSamples = 0;         ///< samples since this stance began (0 = first)
  Quat fusionBefore = Quat::Identity();  ///< fusion attitude before this sample
  Quat fusionAfter = Quat::Identity();   ///< and after it
};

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
  [[nodiscard]] virtual const EstimatorState& state() const = 0;
  [[nodiscard]] const UpdateInfo& info() const { return m_info; }

 protected:
  UpdateInfo m_info;
};

class InsEstimator final : public Estimator {
 public:
  explicit InsEstimator(double gravity) : m_gravity(gravity) {}
  void reset(const EstimatorInit& init) override;
  void step(const ImuSample& s, double dt, const StepContext& ctx) override;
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
  [[nodiscard]] const EstimatorState& state() const override { return m_core.state(); }
  [[nodiscard]] const ErrorStateCore& core() const { return m_core; }

 protected:
  /// The zero-velocity update (and stance pseudo-measurements) of one sample.
  virtual void zuptUpdate(const ImuSample& s, const StepContext& ctx);
  void headingUpdate(const ImuSample& s, const StepContext& ctx);
  void stancePseudoMeasurements(const ImuSample& s, const StepContext& ctx);

  KfConfig m_kf;
  MagAidingConfig m_mag;
  double m_gravity;
  double m_rateHz = 100.0;
  double m_declination = 0.0;
  double m_magRef = 0.0;
  double m_dipRefDeg = 0.0;
  ErrorStateCore m_core;
  Vec3 m_holdPosition = Vec3::Zero();
};

class OekfEstimator final : public KfEstimator {
 public:
  OekfEstimator(const KfConfig& kf, const OekfConfig& oekf, const MagAidingConfig& mag,
                double gravity);
  void reset(const EstimatorInit& init) override;
  [[nodiscard]] const Mat3& measurementNoise() const { return m_r; }

 protected:
  void zuptUpdate(const ImuSample& s, const StepContext& ctx) override;

 private:
  OekfConfig m_oekf;
  Mat3 m_r = Mat3::Identity();  ///< R_{k-1}, adapted by Sage-Husa
  Mat3 m_v = Mat3::Zero();      ///< V_k, recursive innovation covariance (7.2)
  bool m_haveV = false;
  std::size_t m_kR = 0;  ///< Sage-Husa update counter k_R
};

}  // namespace footnav
