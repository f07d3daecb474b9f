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
  m_a = m_p;
  m_qd.setZero();
}

void ErrorStateCore::predict(const ImuSample& s, double dt, const ProcessNoise& q, double gravity) {
  const Vec3 f = s.acc - m_x.ba;
  const Vec3 w = s.gyr - m_x.bg;
  m_step = mechanize(m_x.p, m_x.v, m_x.q, f, w, dt, gravity);

  // F blocks (2.2): F01 = I, F12 = -[f^n x], F13 = -C, F24 = -C.
  const Mat3 fa = -skew(m_step.fn);
  const Mat3& c = m_step.cMid;
  // A = Phi P Phi^T in place: first M = Phi P by row blocks, then A = M Phi^T
  // by column blocks. Each block reads only blocks not yet overwritten
  // (p reads v, v reads theta and ba, theta reads bg), so no copy is needed.
  Mat15& a = m_a;
  a = m_p;
  a.middleRows<3>(kIdxP) += dt * a.middleRows<3>(kIdxV);
  a.middleRows<3>(kIdxV) +=
      dt * (fa.lazyProduct(a.middleRows<3>(kIdxTheta)) - c.lazyProduct(a.middleRows<3>(kIdxBa)));
  a.middleRows<3>(kIdxTheta) -= dt * c.lazyProduct(a.middleRows<3>(kIdxBg));
  a.middleCols<3>(kIdxP) += dt * a.middleCols<3>(kIdxV);
  a.middleCols<3>(kIdxV) += dt * (a.middleCols<3>(kIdxTheta).lazyProduct(fa.transpose()) -
                                  a.middleCols<3>(kIdxBa).lazyProduct(c.transpose()));
  a.middleCols<3>(kIdxTheta) -= dt * a.middleCols<3>(kIdxBg).lazyProduct(c.transpose());

  // Q_k = G Q_c G^T dt, diagonal for isotropic densities (2.2).
  m_qd.segment<3>(kIdxP).setZero();
  m_qd.segment<3>(kIdxV).setConstant(q.accNoise * q.accNoise * dt);
  m_qd.segment<3>(kIdxTheta).setConstant(q.gyroNoise * q.gyroNoise * dt);
  m_qd.segment<3>(kIdxBa).setConstant(q.accBiasWalk * q.accBiasWalk * dt);
  m_qd.segment<3>(kIdxBg).setConstant(q.gyroBiasWalk * q.gyroBiasWalk * dt);
  m_p = m_a;
  m_p.diagonal() += m_qd;
}

void ErrorStateCore::applyFading(double mu, bool velocityOnly) {
  Vec15 l = Vec15::Ones();
  const double sq = std::sqrt(mu);
  if (velocityOnly) {
    l.segment<3>(kIdxV).setConstant(sq);
  } else {
    l.head<8>().setConstant(sq);  // p, v, dtheta_x, dtheta_y: observable by ZUPT
  }
  m_p = l.asDiagonal() * m_a * l.asDiagonal();
  m_p.diagonal() += m_qd;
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
