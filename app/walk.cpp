#include "app/walk.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::app {

void Run::setSummary(RunSummary s) {
  const std::lock_guard lock(m_mutex);
  m_summary = std::move(s);
}

RunSummary Run::summary() const {
  const std::lock_guard lock(m_mutex);
  return m_summary;
}

void Run::setAlignment(const Alignment& a) {
  const std::lock_guard lock(m_mutex);
  m_alignment = a;
}

Alignment Run::alignment() const {
  const std::lock_guard lock(m_mutex);
  return m_alignment;
}

void Walk::setRun(std::shared_ptr<Run> run) {
  const std::lock_guard lock(m_mutex);
  m_run = std::move(run);
}

std::shared_ptr<Run> Walk::run() const {
  const std::lock_guard lock(m_mutex);
  return m_run;
}

void Walk::setCounters(const ReceiverCounters& c) {
  const std::lock_guard lock(m_mutex);
  m_counters = c;
}

ReceiverCounters Walk::counters() const {
  const std::lock_guard lock(m_mutex);
  return m_counters;
}

std::size_t Walk::bytes() const {
  const auto r = run();
  return samples.bytes() + (r ? r->bytes() : 0);
}

double Walk::duration() const {
  const std::size_t n = samples.size();
  return n < 2 ? 0.0 : samples[n - 1].t - samples[0].t;
}

namespace {
std::array<float, 3> toFloat3(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
std::array<double, 3> toArray3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
Vec3 toVec3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
}  // namespace

void EstRec::setVelocity(const Vec3& v) {
  for (int i = 0; i < 3; ++i) {
    vMm[static_cast<std::size_t>(i)] =
        static_cast<std::int16_t>(std::clamp(std::lround(v[i] * 1000.0), -32767L, 32767L));
  }
}

SampleRec toRecord(const ImuSample& s) {
  SampleRec r;
  r.t = s.t;
  r.acc = toArray3(s.acc);
  r.gyr = toArray3(s.gyr);
  r.mag = toArray3(s.mag);
  return r;
}

ImuSample toSample(const SampleRec& r) {
  ImuSample s;
  s.t = r.t;
  s.acc = toVec3(r.acc);
  s.gyr = toVec3(r.gyr);
  s.mag = toVec3(r.mag);
  return s;
}

std::array<float, 3> rpyDeg(const Quat& q) {
  // z-y-x Euler angles of the body-to-nav rotation (log-format.md section 4).
  const Mat3 r = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {static_cast<float>(roll * kRadToDeg), static_cast<float>(pitch * kRadToDeg),
          static_cast<float>(yaw * kRadToDeg)};
}

EpochRec toRecord(const NavEpoch& e) {
  EpochRec r;
  r.t = e.t;
  for (std::size_t i = 0; i < kEstimatorCount; ++i) {
    r.est[i].p = toFloat3(e.est[i].p);
    r.est[i].setVelocity(e.est[i].v);
    r.est[i].rpyDeg = rpyDeg(e.est[i].q);
  }
  r.fusionRpyDeg = rpyDeg(e.fusion);
  const DetectorStats& d = e.detector;
  r.accNorm = d.accNorm;
  r.accVar = d.accVar;
  r.gyroNorm = d.gyroNorm;
  r.shoe = d.shoe;
  r.detThreshold = d.threshold;
  const UpdateInfo& o = e.info[static_cast<std::size_t>(EstimatorId::Oekf)];
  r.oekfWeights = toFloat3(o.weights);
  r.oekfFading = static_cast<float>(o.fading);
  r.oekfRDiag = toFloat3(o.rDiag);
  r.oekfNis = static_cast<float>(o.nis);
  std::uint16_t f = 0;
  if (d.c1) f |= kFlagC1;
  if (d.c2) f |= kFlagC2;
  if (d.c3) f |= kFlagC3;
  if (d.raw) f |= kFlagRaw;
  if (d.stance) f |= kFlagStance;
  if (e.dtClamped) f |= kFlagDtClamped;
  if (e.gap) f |= kFlagGap;
  if (o.updated) f |= kFlagOekfUpdated;
  if (o.outlier) f |= kFlagOekfOutlier;
  if (o.diverged) f |= kFlagOekfDiverged;
  if (o.sliding) f |= kFlagOekfSliding;
  if (e.info[static_cast<std::size_t>(EstimatorId::Kf)].updated) f |= kFlagKfUpdated;
  r.flags = f;
  return r;
}

}  // namespace footnav::app
