#include "nav/analysis/impulse.hpp"

#include <cmath>

namespace footnav::analysis {

bool ImpulseFilter::still(const ImuSample& s) const {
  return std::abs(s.acc.norm() - m_gravity) <= m_cfg.stillAcc && s.gyr.norm() <= m_cfg.stillGyro;
}

void ImpulseFilter::push(const ImuSample& s, std::vector<ImuSample>& out) {
  if (!m_cfg.enabled) {
    out.push_back(s);
    return;
  }
  if (m_cur && m_prev && still(*m_prev) && still(s)) {
    // Sample k between two still ones (so within a few stillAcc of each
    // other): k is an impulse when it stands off their mean by more than the
    // limits.
    ImuSample& k = *m_cur;
    const Vec3 acc = 0.5 * (m_prev->acc + s.acc);
    const Vec3 gyr = 0.5 * (m_prev->gyr + s.gyr);
    if ((k.acc - acc).norm() > m_cfg.acc || (k.gyr - gyr).norm() > m_cfg.gyro) {
      k.acc = acc;
      k.gyr = gyr;  // t, seq and the magnetometer are kept
      ++m_replaced;
    }
  }
  if (m_cur) {
    out.push_back(*m_cur);
    m_prev = m_cur;
  }
  m_cur = s;
}

void ImpulseFilter::finish(std::vector<ImuSample>& out) {
  if (m_cur) out.push_back(*m_cur);
  m_prev = m_cur;
  m_cur.reset();
}

}  // namespace footnav::analysis
