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
  /// propagates P (2.2): A = Phi P Phi^T (kept for the fading factor), P = A + Q.
  /// Phi = I + F dt is applied block-wise: F is sparse, so this costs a
  /// fraction of the dense 15x15 products.
  void predict(const ImuSample& s, double dt, const ProcessNoise& q, double gravity);

  /// Strong tracking (7.2, eq. 24): P = L A L + Q with L = sqrt(mu) on the
  /// ZUPT-observable block (position, velocity, roll, pitch), 1 elsewhere (8.1).
  /// `velocityOnly` fades the velocity block alone.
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
  [[nodiscard]] const Mat15& propagated() const { return m_a; }
  [[nodiscard]] const Vec15& processNoise() const { return m_qd; }
  [[nodiscard]] const MechanizationStep& lastStep() const { return m_step; }

 private:
  void inject(const Vec15& dx);

  EstimatorState m_x;
  Mat15 m_p = Mat15::Zero();
  Mat15 m_a = Mat15::Zero();
  Vec15 m_qd = Vec15::Zero();
  MechanizationStep m_step;
};

template <int M>
Vec15 ErrorStateCore::update(const Eigen::Matrix<double, M, 1>& innovation,
                             const std::array<int, M>& idx, const Eigen::Matrix<double, M, M>& r,
                             const Eigen::Matrix<double, M, 1>& weights) {
  using MatM = Eigen::Matrix<double, M, M>;
  Eigen::Matrix<double, M, 15> hp;  // H P
  for (int i = 0; i < M; ++i) hp.row(i) = m_p.row(idx[i]);
  const MatM hph = hpht<M>(idx);
  const MatM s = hph + r;
  // K = P H^T S^-1 (eq. 14). S is SPD and at most 6x6 with R bounded away from
  // zero: Eigen's closed-form fixed-size inverse is exact enough and cheap.
  const MatM sInv = s.inverse();
  const Eigen::Matrix<double, 15, M> kw =
      hp.transpose().lazyProduct(sInv) * weights.asDiagonal();  // K~ = K F (6.4)
  const Vec15 dx = kw * innovation;
  // Joseph: (I-K~H) P (I-K~H)^T + K~ R K~^T = P - K~HP - (K~HP)^T + K~ (HPH^T + R) K~^T.
  // Small fixed sizes: coefficient-based (lazy) products, no GEMM blocking.
  const Mat15 khp = kw.lazyProduct(hp);
  const Eigen::Matrix<double, 15, M> ks = kw.lazyProduct(s);
  m_p.noalias() += ks.lazyProduct(kw.transpose());
  m_p -= khp;
  m_p -= khp.transpose();
  m_p = 0.5 * (m_p + m_p.transpose()).eval();
  inject(dx);
  return dx;
}

}  // namespace footnav
