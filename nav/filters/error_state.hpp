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

/// Directions of the error state that a measurement must not correct
/// (Schmidt "consider" states): the gain's component along each is removed,
/// and the Joseph form, exact for any gain, keeps P honest about them. At
/// most two orthonormal directions.
struct ConsiderSet {
  int count = 0;
  std::array<Vec15, 2> dir{Vec15::Zero(), Vec15::Zero()};
};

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
  /// With `consider`, the gain leaves those directions of dx untouched
  /// (K' = (I - sum a a^T) K) and P is updated by the Joseph form of K'.
  template <int M>
  Vec15 update(const Eigen::Matrix<double, M, 1>& innovation, const std::array<int, M>& idx,
               const Eigen::Matrix<double, M, M>& r, const Eigen::Matrix<double, M, 1>& weights,
               const ConsiderSet* consider = nullptr);

  /// The consider set of a zero-velocity (or position) measurement: yaw and
  /// the gyro bias along the body's vertical, which ZUPT observes only
  /// through the swing's accelerations, where every unmodelled effect (lever
  /// arm, foot roll in stance, clipping) would be read as a heading error.
  [[nodiscard]] ConsiderSet headingConsiderSet() const;

  /// H P H^T for a selection H.
  template <int M>
  [[nodiscard]] Eigen::Matrix<double, M, M> hpht(const std::array<int, M>& idx) const {
    Eigen::Matrix<double, M, M> s;
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < M; ++j) s(i, j) = m_p(idx[i], idx[j]);
    return s;
  }

  /// After a gap: the nominal state jumps by `displacement`, velocity zero,
  /// attitude `q`; P gains the gap's uncertainty (position, velocity, yaw,
  /// roll and pitch) and loses its now meaningless cross terms with them.
  void resumeAfterGap(const Vec3& displacement, const Quat& q, double positionSigma,
                      double yawSigma);

  /// Adds `variance` to the yaw error's variance (its cross terms kept).
  void inflateYaw(double variance) { m_p(kIdxTheta + 2, kIdxTheta + 2) += variance; }

  [[nodiscard]] EstimatorState& state() { return m_x; }
  [[nodiscard]] const EstimatorState& state() const { return m_x; }
  [[nodiscard]] const Mat15& covariance() const { return m_p; }
  /// H A H^T of the last predict for H = velocity (A = Phi P Phi^T, without Q).
  [[nodiscard]] const Mat3& propagatedVelocity() const { return m_aVel; }
  [[nodiscard]] const Vec15& processNoise() const { return m_qd; }
  [[nodiscard]] const MechanizationStep& lastStep() const { return m_step; }

 private:
  void inject(const Vec15& dx);
  template <int K>
  void subtractSymmetric(const Eigen::Matrix<double, 15, K>& z,
                         const Eigen::Matrix<double, K, K>& mid);

  EstimatorState m_x;
  Mat15 m_p = Mat15::Zero();
  Mat3 m_aVel = Mat3::Zero();
  bool m_fresh = false;  ///< no update since the last predict
  Vec15 m_qd = Vec15::Zero();
  MechanizationStep m_step;
};

template <int K>
void ErrorStateCore::subtractSymmetric(const Eigen::Matrix<double, 15, K>& z,
                                       const Eigen::Matrix<double, K, K>& mid) {
  // P -= Z Mid Z^T, formed column by column on the upper triangle and
  // mirrored below so P stays exactly symmetric (Mid is symmetric).
  const Eigen::Matrix<double, 15, K> tt = z * mid;  // (Mid Z^T)^T
  double* p = m_p.data();                           // column-major: P(i, j) = p[15 j + i]
  // Unrolled, every inner loop has a fixed length.
#pragma GCC unroll 15
  for (int j = 0; j < 15; ++j) {
    double* col = p + 15 * j;
    for (int k = 0; k < K; ++k) {
      const double tjk = tt(j, k);
      const double* uk = z.col(k).data();
      for (int i = 0; i <= j; ++i) col[i] -= uk[i] * tjk;
    }
    for (int i = 0; i < j; ++i) p[15 * i + j] = col[i];  // the mirror, row j
  }
}

template <int M>
Vec15 ErrorStateCore::update(const Eigen::Matrix<double, M, 1>& innovation,
                             const std::array<int, M>& idx, const Eigen::Matrix<double, M, M>& r,
                             const Eigen::Matrix<double, M, 1>& weights,
                             const ConsiderSet* consider) {
  using MatM = Eigen::Matrix<double, M, M>;
  using Mat15M = Eigen::Matrix<double, 15, M>;
  Mat15M ut;  // P H^T = (H P)^T: H selects states, P is symmetric, so columns
  for (int i = 0; i < M; ++i) ut.col(i) = m_p.col(idx[i]);
  const MatM s = hpht<M>(idx) + r;
  // K = P H^T S^-1 (eq. 14). S is SPD and at most 6x6 with R bounded away from
  // zero: Eigen's closed-form fixed-size inverse is exact enough and cheap.
  // The weighted gain (6.4) is K~ = K F = P H^T G with G = S^-1 F.
  const MatM gm = s.inverse() * weights.asDiagonal();
  // Joseph form, exact for any gain (2.5, seed paper eq. 16), with U = H P:
  //   (I-K~H) P (I-K~H)^T + K~ R K~^T = P - K~HP - (K~HP)^T + K~ S K~^T
  //                                  = P - U^T (G + G^T - G S G^T) U,
  // a symmetric rank-M correction (G = S^-1 with the optimal gain: the
  // textbook P - K S K^T). Formed column by column, the upper triangle
  // mirrored below so P stays exactly symmetric.
  if (consider != nullptr && consider->count > 0) {
    // K' = D K with D = I - sum a a^T: X = D P H^T. Joseph form of K' = X G:
    //   P - X G U - U^T G^T X^T + X G S G^T X^T = P - Z Mid Z^T,
    //   Z = [X, U^T], Mid = [[-G S G^T, G], [G^T, 0]] (symmetric).
    Mat15M x = ut;
    for (int k = 0; k < consider->count; ++k) {
      const Vec15& a = consider->dir[static_cast<std::size_t>(k)];
      x -= a * (a.transpose() * ut);
    }
    const Vec15 dxc = x * (gm * innovation);
    Eigen::Matrix<double, 15, 2 * M> z;
    z << x, ut;
    Eigen::Matrix<double, 2 * M, 2 * M> mid2 = Eigen::Matrix<double, 2 * M, 2 * M>::Zero();
    MatM gsg = gm * s * gm.transpose();
    mid2.template topLeftCorner<M, M>() = -0.5 * (gsg + gsg.transpose());
    mid2.template topRightCorner<M, M>() = gm;
    mid2.template bottomLeftCorner<M, M>() = gm.transpose();
    subtractSymmetric<2 * M>(z, mid2);
    m_fresh = false;
    inject(dxc);
    return dxc;
  }
  const Vec15 dx = ut * (gm * innovation);
  MatM mid = gm + gm.transpose() - gm * s * gm.transpose();
  mid = (0.5 * (mid + mid.transpose())).eval();
  subtractSymmetric<M>(ut, mid);
  m_fresh = false;
  inject(dx);
  return dx;
}

}  // namespace footnav
