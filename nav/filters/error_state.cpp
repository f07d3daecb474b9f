#include "nav/filters/error_state.hpp"

#include "nav/attitude/rotation.hpp"

#include <cmath>

namespace footnav {

void ErrorStateCore::reset(const EstimatorState& x0, const InitialUncertainty& p0) {
  m_x = x0;
  Vec15 sd;
  const double att = p0.attitudeDeg * kDegToRad;
  const double bg = p0.gyroBiasDeg * kDegToRad;
  sd << Vec3::Constant(p0.position), Vec3::Constant(p0.velocity), Vec3::Constant(att),
      Vec3::Constant(p0.accBias), Vec3::Constant(bg);
  m_p = sd.cwiseAbs2().asDiagonal();
  m_aVel = m_p.block<3, 3>(kIdxV, kIdxV);
  m_fresh = false;
  m_qd.setZero();
}

void ErrorStateCore::predict(const ImuSample& s, double dt, const ProcessNoise& q, double gravity) {
  const Vec3 f = s.acc - m_x.ba;
  const Vec3 w = s.gyr - m_x.bg;
  m_step = mechanize(m_x.p, m_x.v, m_x.q, f, w, dt, gravity);

  // F blocks (2.2): F01 = I, F12 = -[f^n x], F13 = -C, F24 = -C.
  // A = Phi P Phi^T with Phi = I + F dt expands to
  //   A = P + dt (G + G^T) + dt^2 F P F^T,   G = F P.
  // G has only the p, v, theta rows and F P F^T only the top-left 9 x 9
  // block, so F's sparsity is used twice. G is formed as its transpose
  // G^T = P F^T (P is symmetric): combinations of P's contiguous columns,
  // which vectorize. Every term is added in a symmetric form, so A is
  // exactly symmetric.
  const Mat3 fa = -skew(m_step.fn);
  const Mat3& c = m_step.cMid;
  // Plain loops over P's contiguous columns (the inner index i): GCC
  // vectorizes them, where Eigen's generic kernels for these odd fixed
  // sizes do not.
  double* p = m_p.data();  // column-major, 15 x 15
  constexpr int n = 15;
  alignas(16) double gt[9][n];  // column j of G^T = P F^T (P symmetric)
  for (int r = 0; r < 3; ++r) {
    const double* pv = p + (kIdxV + r) * n;
    for (int i = 0; i < n; ++i) gt[r][i] = pv[i];
    const double f0 = fa(r, 0), f1 = fa(r, 1), f2 = fa(r, 2);
    const double c0 = c(r, 0), c1 = c(r, 1), c2 = c(r, 2);
    const double* t0 = p + kIdxTheta * n;
    const double* a0 = p + kIdxBa * n;
    const double* g0 = p + kIdxBg * n;
    for (int i = 0; i < n; ++i) {
      gt[3 + r][i] = f0 * t0[i] + f1 * t0[n + i] + f2 * t0[2 * n + i] -
                     (c0 * a0[i] + c1 * a0[n + i] + c2 * a0[2 * n + i]);
      gt[6 + r][i] = -(c0 * g0[i] + c1 * g0[n + i] + c2 * g0[2 * n + i]);
    }
  }
  // A = P + dt (G + G^T) + dt^2 F P F^T on the upper triangle of the top-left
  // 9 x 9 block, each value written to both halves: A is exactly symmetric.
  // (F P F^T)(i, j) = (F G^T)(i, j): row i of F with column j of G^T.
  const double dt2 = dt * dt;
  for (int j = 0; j < 9; ++j) {
    const double* g = gt[j];
    for (int i = 0; i <= j; ++i) {
      const int r = i % 3;
      double fpf;
      if (i < 3) {
        fpf = g[kIdxV + r];
      } else if (i < 6) {
        fpf = fa(r, 0) * g[kIdxTheta] + fa(r, 1) * g[kIdxTheta + 1] + fa(r, 2) * g[kIdxTheta + 2] -
              (c(r, 0) * g[kIdxBa] + c(r, 1) * g[kIdxBa + 1] + c(r, 2) * g[kIdxBa + 2]);
      } else {
        fpf = -(c(r, 0) * g[kIdxBg] + c(r, 1) * g[kIdxBg + 1] + c(r, 2) * g[kIdxBg + 2]);
      }
      const double v = p[j * n + i] + dt * (g[i] + gt[i][j]) + dt2 * fpf;
      p[j * n + i] = v;
      p[i * n + j] = v;
    }
  }
  // The bias rows of dt G^T (G has none), and their mirror in the top rows.
  for (int j = 0; j < 9; ++j) {
    double* col = p + j * n;
    for (int i = 9; i < n; ++i) col[i] += dt * gt[j][i];
  }
  for (int j = 9; j < n; ++j)
    for (int i = 0; i < 9; ++i) p[j * n + i] = p[i * n + j];
  m_aVel = m_p.block<3, 3>(kIdxV, kIdxV);  // H A H^T for the fading factor (7.2)

  // Q_k = G Q_c G^T dt, diagonal for isotropic densities (2.2).
  m_qd.segment<3>(kIdxP).setZero();
  m_qd.segment<3>(kIdxV).setConstant(q.accNoise * q.accNoise * dt);
  m_qd.segment<3>(kIdxTheta).setConstant(q.gyroNoise * q.gyroNoise * dt);
  m_qd.segment<3>(kIdxBa).setConstant(q.accBiasWalk * q.accBiasWalk * dt);
  m_qd.segment<3>(kIdxBg).setConstant(q.gyroBiasWalk * q.gyroBiasWalk * dt);
  m_p.diagonal() += m_qd;
  m_fresh = true;
}

void ErrorStateCore::applyFading(double mu, bool velocityOnly) {
  // Right after predict P = A + Q, so A is P - Q: no copy of A is kept.
  if (!m_fresh) return;
  Vec15 l = Vec15::Ones();
  const double sq = std::sqrt(mu);
  if (velocityOnly) {
    l.segment<3>(kIdxV).setConstant(sq);
  } else {
    l.head<8>().setConstant(sq);  // p, v, dtheta_x, dtheta_y: observable by ZUPT
  }
  m_p.diagonal() -= m_qd;
  m_p = l.asDiagonal() * m_p * l.asDiagonal();
  m_p.diagonal() += m_qd;
}

void ErrorStateCore::resumeAfterGap(const Vec3& displacement, const Quat& q, double positionSigma,
                                    double yawSigma) {
  m_x.p += displacement;
  m_x.v.setZero();
  m_x.q = q.normalized();
  // The biases keep their estimates and covariance; position, velocity and
  // attitude start over from what the gap leaves known.
  const Mat15 keep = m_p;
  m_p.topRows<9>().setZero();
  m_p.leftCols<9>().setZero();
  m_p.bottomRightCorner<6, 6>() = keep.bottomRightCorner<6, 6>();
  const double pv = keep.block<3, 3>(kIdxP, kIdxP).trace() / 3.0;
  for (int i = 0; i < 3; ++i) {
    m_p(kIdxP + i, kIdxP + i) = pv + (i < 2 ? positionSigma * positionSigma : 0.01);
    m_p(kIdxV + i, kIdxV + i) = 0.05 * 0.05;
  }
  const double tilt = 2.0 * kDegToRad;
  m_p(kIdxTheta, kIdxTheta) = tilt * tilt;
  m_p(kIdxTheta + 1, kIdxTheta + 1) = tilt * tilt;
  m_p(kIdxTheta + 2, kIdxTheta + 2) = keep(kIdxTheta + 2, kIdxTheta + 2) + yawSigma * yawSigma;
  m_fresh = false;
}

ConsiderSet ErrorStateCore::headingConsiderSet() const {
  ConsiderSet c;
  c.count = 2;
  c.dir[0].setZero();
  c.dir[0](kIdxTheta + 2) = 1.0;  // yaw (dtheta in n, about up)
  c.dir[1].setZero();
  c.dir[1].segment<3>(kIdxBg) = m_x.q.conjugate() * Vec3::UnitZ();  // body vertical, unit
  return c;
}

void ErrorStateCore::inject(const Vec15& dx) {
  // 2.5: inject into the nominal state and reset the error state to zero.
  m_x.p += dx.segment<3>(kIdxP);
  m_x.v += dx.segment<3>(kIdxV);
  m_x.q = (quatExp(dx.segment<3>(kIdxTheta)) * m_x.q).normalized();  // left: dtheta in n
  m_x.ba += dx.segment<3>(kIdxBa);
  m_x.bg += dx.segment<3>(kIdxBg);
}

}  // namespace footnav
