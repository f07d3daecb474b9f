// The 15-state error-state algebra shared by KF and OEKF (algorithms.md
// 2.2-2.5), in one place so no filter writes its own Joseph form.
// Error state dx = [dp(0-2), dv(3-5), dtheta(6-8), dba(9-11), dbg(12-14)],
// true minus estimate, dtheta in n (left perturbation).
#pragma once

#include "nav/config.hpp"
#include "nav/ins/strapdown.hpp"
#include "nav/pipeline.hpp"
#include "nav/types.hpp"

#include <array>

namespace footnav {

using Vec15 = Eigen::Matrix<double, 15, 1>;
using Mat15 = Eigen::Matrix<double, 15, 15>;

inline constexpr int kIdxP = 0;
inline constexpr int kIdxV = 3;
inline constexpr int kIdxTheta = 6;
inline constexpr int kIdxBa = 9;
inline constexpr int kIdxBg = 12;

class ErrorStateCore {
 public:
  void reset(const EstimatorState& x0, const InitialUncertainty& p0);

  /// Mechanizes the nominal state with bias-corrected inputs (2.1) and
  /// propagates P (2.2): A = Phi P Phi^T, P = A + Q.
  /// Phi = I + F dt is applied block-wise: F is sparse, so this costs a
  /// fraction of the dense 15x15 products.
  void predict(const ImuSample& s, double dt, const ProcessNoise& q, double gravity);

  /// Strong tracking (7.2, eq. 24): P = L A L + Q with L = sqrt(mu) on the
  /// ZUPT-observable block (position, velocity, roll, pitch), 1 elsewhere (8.1).
  /// `velocityOnly` fades the velocity block alone. Acts between predict and
  /// the first update of the step (A = P - Q then); a no-op anywhere else.
  void applyFading(double mu, bool velocityOnly = false);

  /// Measurement whose H selects error-state components `idx` (every
  /// measurement of 2.3 is of this form). The gain is K diag(weights)
  /// (weights = 1: the optimal gain; 6.4 otherwise); P by the Joseph form,
  /// exact for any gain (2.5, seed paper eq. 16). Injects and resets dx.
  /// Returns the error-state estimate dx that was injected.
  template <int M>
  Vec15 update(const Eigen::Matrix<double, M, 1>& innovation, const std::array<int, M>& idx,
               const Eigen::Matrix<double, M, M>& r, const Eigen::Matrix<double, M, 1>& weights);

  /// H P H^T for a selection H.
  template <int M>
  [[nodiscard]] Eigen::Matrix<double, M, M> hpht(const std::array<int, M>& idx) const {
    Eigen::Matrix<double, M, M> s;
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < M; ++j) s(i, j) = m_p(idx[i], idx[j]);
    return s;
  }

  [[nodiscard]] EstimatorState& state() { return m_x; }
  [[nodiscard]] const EstimatorState& state() const { return m_x; }
  [[nodiscard]] const Mat15& covariance() const { return m_p; }
  /// H A H^T of the last predict for H = velocity (A = Phi P Phi^T, without Q).
  [[nodiscard]] const Mat3& propagatedVelocity() const { return m_aVel; }
  [[nodiscard]] const Vec15& processNoise() const { return m_qd; }
  [[nodiscard]] const MechanizationStep& lastStep() const { return m_step; }

 private:
  void inject(const Vec15& dx);

  EstimatorState m_x;
  Mat15 m_p = Mat15::Zero();
  Mat3 m_aVel = Mat3::Zero();
  bool m_fresh = false;  ///< no update since the last predict
  Vec15 m_qd = Vec15::Zero();
  MechanizationStep m_step;
};

template <int M>
Vec15 ErrorStateCore::update(const Eigen::Matrix<double, M, 1>& innovation,
                             const std::array<int, M>& idx, const Eigen::Matrix<double, M, M>& r,
                             const Eigen::Matrix<double, M, 1>& weights) {
  using MatM = Eigen::Matrix<double, M, M>;
  using Mat15M = Eigen::Matrix<double, 15, M>;
  Mat15M ut;  // P H^T = (H P)^T: H selects states, P is symmetric, so columns
  for (int i = 0; i < M; ++i) ut.col(i) = m_p.col(idx[i]);
  const MatM s = hpht<M>(idx) + r;
  // K = P H^T S^-1 (eq. 14). S is SPD and at most 6x6 with R bounded away from
  // zero: Eigen's closed-form fixed-size inverse is exact enough and cheap.
  // The weighted gain (6.4) is K~ = K F = P H^T G with G = S^-1 F.
  const MatM gm = s.inverse() * weights.asDiagonal();
  const Vec15 dx = ut * (gm * innovation);
  // Joseph form, exact for any gain (2.5, seed paper eq. 16), with U = H P:
  //   (I-K~H) P (I-K~H)^T + K~ R K~^T = P - K~HP - (K~HP)^T + K~ S K~^T
  //                                  = P - U^T (G + G^T - G S G^T) U,
  // a symmetric rank-M correction (G = S^-1 with the optimal gain: the
  // textbook P - K S K^T). Formed column by column, the upper triangle
  // mirrored below so P stays exactly symmetric.
  MatM mid = gm + gm.transpose() - gm * s * gm.transpose();
  mid = (0.5 * (mid + mid.transpose())).eval();
  const Mat15M tt = ut * mid;  // (mid U)^T
  double* p = m_p.data();      // column-major: P(i, j) = p[15 j + i]
  // Unrolled, every inner loop has a fixed length.
#pragma GCC unroll 15
  for (int j = 0; j < 15; ++j) {
    double* col = p + 15 * j;
    for (int k = 0; k < M; ++k) {
      const double tjk = tt(j, k);
      const double* uk = ut.col(k).data();
      for (int i = 0; i <= j; ++i) col[i] -= uk[i] * tjk;
    }
    for (int i = 0; i < j; ++i) p[15 * i + j] = col[i];  // the mirror, row j
  }
  m_fresh = false;
  inject(dx);
  return dx;
}

}  // namespace footnav
