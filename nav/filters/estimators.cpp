#include "nav/filters/estimators.hpp"

#include "nav/attitude/fusion.hpp"
#include "nav/attitude/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace footnav {
namespace {
constexpr std::array<int, 3> kVel{kIdxV, kIdxV + 1, kIdxV + 2};
constexpr std::array<int, 3> kPos{kIdxP, kIdxP + 1, kIdxP + 2};
constexpr std::array<int, 3> kGyroBias{kIdxBg, kIdxBg + 1, kIdxBg + 2};
constexpr std::array<int, 1> kYaw{kIdxTheta + 2};

EstimatorState initialState(const EstimatorInit& init) {
  EstimatorState x;
  x.p = init.position;
  x.q = init.alignment.q;
  x.bg = init.alignment.gyroBias;
  return x;
}

// S is SPD (3x3): the closed-form inverse is exact enough and far cheaper than a
// pivoting factorization.
double nis3(const Vec3& v, const Mat3& s) { return v.dot(s.inverse() * v); }

/// Activation weights of eqs. 18-21 [I-8]: component i is normal while
/// M_i = v_i^2 <= G_i + eps_i, with G_i = S_ii and eps_i = (kappa^2 - 1) G_i;
/// otherwise f_i = sqrt(G_i + eps_i) / sqrt(M_i), which clips f_i v_i to
/// kappa sqrt(S_ii) (a Huber limiter, 6.3).
Vec3 activationWeights(const Vec3& v, const Mat3& s, double kappa) {
  Vec3 f = Vec3::Ones();
  for (int i = 0; i < 3; ++i) {
    const double g = s(i, i);
    const double eps = (kappa * kappa - 1.0) * g;
    const double mi = v(i) * v(i);
    if (mi > g + eps) f(i) = std::sqrt(g + eps) / std::sqrt(mi);
  }
  return f;
}
}  // namespace

Quat relevelKeepingYaw(const Quat& before, const Vec3& upBody) {
  return levelAttitude(upBody, yawOf(before)).normalized();
}

// ---------------------------------------------------------------- gaps

namespace {
constexpr double kWalkWindowSeconds = 4.0;  ///< strides averaged for the walking velocity
}  // namespace

void Estimator::noteStance(const ImuSample& s, const StepContext& ctx) {
  if (!ctx.stance) return;
  const Vec3& p = state().p;
  if (ctx.stanceSamples == 0) {
    m_anchors.push_back({s.t, p});
    std::size_t drop = 0;
    while (drop + 1 < m_anchors.size() && m_anchors[drop].t < s.t - kWalkWindowSeconds) ++drop;
    m_anchors.erase(m_anchors.begin(), m_anchors.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  m_haveStance = true;
  m_lastStanceT = s.t;
  m_lastStanceP = p;
}

Vec3 Estimator::resumePosition(double t, double turn, double& seconds) const {
  if (!m_haveStance) {
    seconds = 0.0;
    return state().p;
  }
  seconds = std::max(0.0, t - m_lastStanceT);
  Vec3 v = Vec3::Zero();
  if (m_anchors.size() >= 2) {
    const Anchor& a = m_anchors.front();
    const double span = m_lastStanceT - a.t;
    // Horizontal only: a gap on a staircase is not bridged upwards.
    if (span >= 0.8) v.head<2>() = (m_lastStanceP - a.p).head<2>() / span;
  }
  v = Eigen::AngleAxisd(0.5 * turn, Vec3::UnitZ()) * v;
  return m_lastStanceP + v * seconds;
}

void Estimator::clearStanceHistory() {
  m_anchors.clear();
  m_haveStance = false;
}

// ---------------------------------------------------------------- INS

void InsEstimator::resumeAfterGap(const GapResume& g) {
  double seconds = 0.0;
  m_x.p = resumePosition(g.t, g.turn, seconds);
  m_x.v.setZero();
  m_x.q = relevelKeepingYaw(m_x.q, g.up);
  m_info = UpdateInfo{};
}

void InsEstimator::reset(const EstimatorInit& init) {
  m_x = initialState(init);
  m_info = UpdateInfo{};
  clearStanceHistory();
}

void InsEstimator::step(const ImuSample& s, double dt, const StepContext& ctx) {
  m_info = UpdateInfo{};
  // Attitude from the fusion filter (option A, 3.5); specific force rotated
  // at mid-interval (2.1); the only correction is the ZUPT velocity reset.
  // slerp at t = 1/2 is the normalized sum of the two (sign-aligned) quaternions.
  const Quat& q1 = ctx.fusionAfter;
  const double sign = ctx.fusionBefore.dot(q1) < 0.0 ? -1.0 : 1.0;
  const Quat qMid(ctx.fusionBefore.coeffs() + sign * q1.coeffs());
  const Quat qMidN = qMid.normalized();
  integrateVelocityPosition(m_x.p, m_x.v, qMidN * s.acc, dt, m_gravity);
  m_x.q = ctx.fusionAfter;
  if (ctx.stance) {
    m_info.innovation = -m_x.v;
    m_info.updated = true;
    m_x.v.setZero();
  }
  noteStance(s, ctx);
}

// ---------------------------------------------------------------- KF

KfEstimator::KfEstimator(const KfConfig& kf, const MagAidingConfig& mag, double gravity)
    : m_kf(kf), m_mag(mag), m_gravity(gravity) {}

void KfEstimator::reset(const EstimatorInit& init) {
  m_core.reset(initialState(init), m_kf.initial);
  m_rateHz = init.rateHz;
  m_declination = init.declinationRad;
  m_magRef = init.alignment.magFieldUt;
  m_dipRefDeg = init.alignment.magDipDeg;
  m_holdPosition = init.position;
  m_zaruEvery = m_kf.zaruHz > 0.0
                    ? std::max<std::size_t>(
                          1, static_cast<std::size_t>(std::lround(init.rateHz / m_kf.zaruHz)))
                    : 1;
  m_zaruCount = 0;
  m_zaruSum.setZero();
  m_refusing = false;
  m_recoveries = 0;
  m_info = UpdateInfo{};
  clearStanceHistory();
}

void KfEstimator::resumeAfterGap(const GapResume& g) {
  double seconds = 0.0;
  // The heading after the gap: where the magnetometer measured it (against
  // this filter's own levelled attitude), the turn it shows is taken now and
  // half of it for the walking direction over the gap; else the pre-gap yaw.
  Quat q = relevelKeepingYaw(m_core.state().q, g.up);
  double turn = 0.0;
  if (m_mag.enabled && g.mag.allFinite()) {
    turn = magneticYawError(q, g.mag, g.declinationRad);
    q = (Eigen::AngleAxisd(turn, Vec3::UnitZ()) * q).normalized();
  }
  const Vec3 p = resumePosition(g.t, turn, seconds);
  m_core.resumeAfterGap(p - m_core.state().p, q, g.speedSigma * seconds, g.yawRateSigma * seconds);
  m_holdPosition = m_core.state().p;
  m_zaruCount = 0;
  m_zaruSum.setZero();
  m_info = UpdateInfo{};
}

void KfEstimator::step(const ImuSample& s, double dt, const StepContext& ctx) {
  m_info = UpdateInfo{};
  m_core.predict(s, dt, m_kf.noise, m_gravity);
  if (!ctx.stance) return;  // 8 step 5: P = P-
  zuptUpdate(s, ctx);
  stancePseudoMeasurements(s, ctx);
  headingUpdate(s, ctx);
  noteStance(s, ctx);
}

void KfEstimator::zuptUpdate(const ImuSample& /*s*/, const StepContext& /*ctx*/) {
  // 2.3: z = 0 - v^, H = [0 I 0 0 0], R fixed; with reset, v_k = z_k [I-7].
  const Vec3 v = -m_core.state().v;
  const Mat3 r = Mat3::Identity() * (m_kf.sigmaZupt * m_kf.sigmaZupt);
  Vec3 w = Vec3::Ones();
  const Mat3 s = m_core.hpht<3>(kVel) + r;
  if (m_kf.innovationClip > 0.0) w = activationWeights(v, s, m_kf.innovationClip);
  m_info.nis = nis3(v, s);
  const ConsiderSet c = considerSet();
  m_core.update<3>(v, kVel, r, w, &c);
  m_info.updated = true;
  m_info.innovation = v;
  m_info.weights = w;
  m_info.rDiag = r.diagonal();
}

ConsiderSet KfEstimator::considerSet() const {
  return m_kf.headingConsider ? m_core.headingConsiderSet() : ConsiderSet{};
}

void KfEstimator::stancePseudoMeasurements(const ImuSample& s, const StepContext& ctx) {
  if (m_kf.positionHold) {  // [I-2]: hold the position of the first stance sample
    if (ctx.stanceSamples == 0) {
      m_holdPosition = m_core.state().p;
    } else {
      const Vec3 v = m_holdPosition - m_core.state().p;
      const Mat3 r = Mat3::Identity() * (m_kf.sigmaPositionHold * m_kf.sigmaPositionHold);
      const ConsiderSet c = considerSet();
      m_core.update<3>(v, kPos, r, Vec3::Ones(), &c);
    }
  }
  // Zero angular rate in the core of the stance, while the foot is not
  // turning. The rates of zaruEvery such samples are averaged into one
  // update with 1/k of the variance: the information of k updates at the
  // cost of one.
  if (!m_kf.zaru) return;
  const Vec3 w = s.gyr - m_core.state().bg;
  if (ctx.stanceSamples < 2) {  // a new stance: nothing carried over
    m_zaruCount = 0;
    m_zaruSum.setZero();
    return;
  }
  if (m_kf.zaruGyroMax > 0.0 && w.norm() >= m_kf.zaruGyroMax) return;
  m_zaruSum += s.gyr;
  if (++m_zaruCount < m_zaruEvery) return;
  const double k = static_cast<double>(m_zaruCount);
  const Vec3 v = m_zaruSum / k - m_core.state().bg;
  const Mat3 r = Mat3::Identity() * (m_kf.sigmaZaru * m_kf.sigmaZaru / k);
  m_core.update<3>(v, kGyroBias, r, Vec3::Ones());
  m_zaruCount = 0;
  m_zaruSum.setZero();
}

void KfEstimator::headingUpdate(const ImuSample& s, const StepContext& ctx) {
  // 2.3 magnetic heading, gated (3.3) so that indoor disturbances cannot drag yaw:
  // field strength and dip must match the alignment's, the stance must have
  // settled, and the innovation must be plausible. About 10 updates a second.
  if (!m_mag.enabled || m_magRef <= 0.0 || !s.hasMag()) return;
  // Settle for minStanceSeconds, or for 4/5 of the walker's recent stances
  // where those are shorter, a fast walk's or a run's: else such a walk gets
  // no heading at all. The heading is still taken late in the stance, after
  // the most zero-velocity updates have levelled the attitude it is computed
  // with.
  auto settle = static_cast<std::size_t>(std::lround(m_mag.minStanceSeconds * m_rateHz));
  if (ctx.recentStanceSamples > 0) {
    settle = std::min(settle, std::max<std::size_t>(1, ctx.recentStanceSamples * 4 / 5));
  }
  const auto every =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(m_rateHz / 10.0)));
  if (ctx.stanceSamples < settle || (ctx.stanceSamples - settle) % every != 0) return;
  const Quat& q = m_core.state().q;
  if (!magneticGate(q, s.mag, m_magRef, m_dipRefDeg, m_mag.fieldTolerance, m_mag.dipToleranceDeg))
    return;
  const double z = magneticYawError(q, s.mag, m_declination);
  const double sigma = m_mag.sigmaDeg * kDegToRad;
  // The gate widens with the filter's own yaw uncertainty (3 sigma of the
  // innovation), so a heading that a gap left unknown can be found again.
  const double yawVar = m_core.covariance()(kIdxTheta + 2, kIdxTheta + 2);
  const double gate =
      std::max(m_mag.innovationGateDeg * kDegToRad, 3.0 * std::sqrt(yawVar + sigma * sigma));
  if (std::abs(z) > gate) {
    // Refused. A disturbance is local: the walker passes it. A heading the
    // filter itself lost is refused stance after stance, wherever the
    // walker goes: after recoverySeconds of nothing but refusals, the filter
    // gives its yaw the uncertainty of the innovation and takes the heading.
    if (m_mag.recoverySeconds <= 0.0) return;
    if (!m_refusing) {
      m_refusing = true;
      m_refusedSince = s.t;
      m_refusedCount = 0;
    }
    ++m_refusedCount;
    if (s.t - m_refusedSince < m_mag.recoverySeconds || m_refusedCount < kRecoveryUpdates) return;
    m_core.inflateYaw(z * z);
    m_refusing = false;
    ++m_recoveries;
  }
  m_refusing = false;
  m_core.update<1>(Eigen::Matrix<double, 1, 1>(z), kYaw, Eigen::Matrix<double, 1, 1>(sigma * sigma),
                   Eigen::Matrix<double, 1, 1>(1.0));
  m_info.headingAided = true;
}

// ---------------------------------------------------------------- OEKF

OekfEstimator::OekfEstimator(const KfConfig& kf, const OekfConfig& oekf, const MagAidingConfig& mag,
                             double gravity)
    : KfEstimator(kf, mag, gravity), m_oekf(oekf) {}

void OekfEstimator::reset(const EstimatorInit& init) {
  KfEstimator::reset(init);
  m_r = Mat3::Identity() * (m_kf.sigmaZupt * m_kf.sigmaZupt);  // R_0 = sigma_zv^2 I
  m_v.setZero();
  m_haveV = false;
  m_kR = 0;
  m_slide = Slide{};
  m_lastSlideT = -1e300;
  m_window.clear();
  m_slideSamples.clear();
  m_slideOnset = std::max<std::size_t>(
      2, static_cast<std::size_t>(std::lround(m_oekf.slideOnsetSeconds * init.rateHz)));
  m_slideMax = std::max<std::size_t>(
      m_slideOnset, static_cast<std::size_t>(std::lround(m_oekf.slideMaxSeconds * init.rateHz)));
  m_window.reserve(m_slideOnset);
  m_slideSamples.reserve(2 * m_slideOnset + 1);
}

void OekfEstimator::resumeAfterGap(const GapResume& g) {
  KfEstimator::resumeAfterGap(g);
  m_slide = Slide{};
  m_window.clear();
  m_slideSamples.clear();
}

void OekfEstimator::step(const ImuSample& s, double dt, const StepContext& ctx) {
  m_info = UpdateInfo{};
  m_core.predict(s, dt, m_kf.noise, m_gravity);
  if (!ctx.stance) {
    m_slide = Slide{};
    return;
  }
  if (m_oekf.slideTest && m_oekf.outlierTest && slideTest(s, dt, ctx)) return;
  zuptUpdate(s, ctx);
  stancePseudoMeasurements(s, ctx);
  headingUpdate(s, ctx);
  noteStance(s, ctx);
}

void OekfEstimator::restartSlideTest(const Vec3& prevV) {
  m_slide = Slide{};
  m_slide.prevV = prevV;
  m_window.clear();
  m_slidePoint[0] = m_core;  // after predict, before this sample's update
  m_slidePoint[1] = m_core;
  m_slideSamples.clear();
}

bool OekfEstimator::slideTest(const ImuSample& s, double dt, const StepContext& ctx) {
  // A foot that slides while the detector says stance (algorithms.md 8.1)
  // makes the zero-velocity measurement wrong, not the state. An optimal
  // filter's innovations are white (orthogonal, 6.1); a slide makes them
  // point one way sample after sample as the INS follows the foot. So the
  // test is on the window of the last n updates (slideOnsetSeconds): their
  // sum against its standard deviation sqrt(sum S_ii), which does not depend
  // on the sample rate as a per-sample gate does. Two more things tell a
  // slide from a filter that drifted (a velocity left wrong by the swing, a
  // sensor spike): the innovation did not get there in a jump, and the IMU
  // itself sees the foot accelerate, which a drifted state does not need.
  // Then the OEKF rolls back to before the window and coasts on the INS
  // until the foot is still again.
  const Vec3 v = -m_core.state().v;
  const Mat3 sv = m_core.hpht<3>(kVel) + m_r;
  const Vec3 sd = sv.diagonal();
  // The raw specific force in n: the bias estimate is what a drifted filter
  // gets wrong, so it must not make the foot look as if it moved.
  const bool moving = (m_core.lastStep().cMid * s.acc).head<2>().norm() > m_oekf.slideAcc;
  Slide& sl = m_slide;
  const auto coast = [&] {
    m_info.innovation = v;
    m_info.weights.setZero();  // the measurement is not used
    m_info.outlier = true;
    m_info.sliding = true;
    m_info.rDiag = m_r.diagonal();
    m_info.nis = nis3(v, sv);
    return true;
  };
  if (sl.coasting) {
    // The foot is still again when the innovation is back inside the gate
    // the slide began with, or the IMU has seen no acceleration for n samples.
    ++sl.coasted;
    sl.still = moving ? 0 : sl.still + 1;
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && std::abs(v(i)) <= sl.gate(i);
    if (!inside && sl.still < m_slideOnset && sl.coasted < m_slideMax) return coast();
    // Updates resume (a residual velocity is the state's error now), and the
    // test starts afresh from here.
    restartSlideTest(v);
    return false;
  }
  const std::size_t n = m_slideOnset;
  // Rollback points: the stance's first sample, then every n samples.
  if (ctx.stanceSamples == 0) {
    restartSlideTest(Vec3::Zero());
  } else {
    m_slideSamples.emplace_back(s, dt);
    if (++sl.sinceNewer >= n) {
      m_slideSamples.erase(m_slideSamples.begin(),
                           m_slideSamples.begin() + static_cast<std::ptrdiff_t>(sl.olderToNewer));
      // The older point becomes the newer one's; the newer is this sample.
      m_slideNewer = 1 - m_slideNewer;
      m_slidePoint[m_slideNewer] = m_core;
      sl.olderToNewer = sl.sinceNewer;
      sl.sinceNewer = 0;
    }
  }
  // The window: a jump is an innovation 2 kappa sigma from the one before
  // (from zero at the stance's first update).
  WindowEntry w{v, sd, moving, false};
  const Vec3 dv = v - sl.prevV;
  for (int i = 0; i < 3; ++i)
    w.jump = w.jump || std::abs(dv(i)) > 2.0 * m_oekf.kappa * std::sqrt(sd(i));
  sl.prevV = v;
  if (m_window.size() < n) {
    m_window.push_back(w);
  } else {
    const WindowEntry& old = m_window[sl.updates % n];
    sl.sumV -= old.v;
    sl.sumS -= old.s;
    m_window[sl.updates % n] = w;
  }
  ++sl.updates;
  sl.sumV += v;
  sl.sumS += sd;
  if (m_window.size() < n) return false;
  bool off = false;
  for (int i = 0; i < 3; ++i)
    off = off || std::abs(sl.sumV(i)) > m_oekf.slideSigma * std::sqrt(sl.sumS(i));
  if (!off) return false;
  bool moved = false;
  bool jumped = false;
  for (const WindowEntry& e : m_window) {
    moved = moved || e.moving;
    jumped = jumped || e.jump;
  }
  if (!moved || jumped) return false;
  // A slide is a rare event: one that follows another within the refractory
  // time is a gait the test misreads (a fast foot-flat that never settles),
  // and coasting through stance after stance would leave the OEKF unaided.
  if (s.t - m_lastSlideT < m_oekf.slideRefractorySeconds) return false;
  m_lastSlideT = s.t;
  // A slide: back to the older point, then the INS alone through the samples
  // since (this one included).
  m_core = m_slidePoint[1 - m_slideNewer];
  for (const auto& [sample, step] : m_slideSamples)
    m_core.predict(sample, step, m_kf.noise, m_gravity);
  sl.coasting = true;
  sl.coasted = 0;
  sl.still = 0;
  for (int i = 0; i < 3; ++i) sl.gate(i) = m_oekf.kappa * std::sqrt(sd(i));
  return coast();
}

void OekfEstimator::zuptUpdate(const ImuSample& /*s*/, const StepContext& ctx) {
  // Section 8, steps 6-15.
  const Vec3 v = -m_core.state().v;     // 6: z = v (reset form)
  Mat3 s = m_core.hpht<3>(kVel) + m_r;  // 7
  Vec3 f = Vec3::Ones();                // 8: eqs. 18-21 [I-8]
  if (m_oekf.outlierTest) f = activationWeights(v, s, m_oekf.kappa);
  const Vec3 vw = f.cwiseProduct(v);  // v~ = F v
  const bool outlier = (f.array() < 1.0).any();
  if (!m_haveV) {  // 9
    m_v = vw * vw.transpose();
    m_haveV = true;
  } else {
    m_v = (m_oekf.rho * m_v + vw * vw.transpose()) / (1.0 + m_oekf.rho);
  }
  double mu = 1.0;
  const bool diverged =
      m_oekf.divergenceTest && vw.squaredNorm() > m_oekf.lambda * s.trace();  // 10
  if (diverged) {                                // 11: eqs. 24-27 [I-10]
    const Mat3 a = m_core.propagatedVelocity();  // H A H^T
    const Mat3 hqh = m_core.processNoise().segment<3>(kIdxV).asDiagonal();
    const double num = (m_v - hqh - m_oekf.beta * m_r).trace();
    const double den = a.trace();
    if (den > 0.0) mu = std::clamp(num / den, 1.0, m_oekf.muMax);
    if (mu > 1.0) {
      m_core.applyFading(mu, m_oekf.fadeVelocityOnly);
      s = m_core.hpht<3>(kVel) + m_r;
    }
    // The whole innovation vector is off: the state is wrong, not the
    // measurement, so clipping would only delay the correction.
    if (m_oekf.trustOnDivergence) f = Vec3::Ones();
  }
  m_info.nis = nis3(v, s);
  // 12-14, 16. The weight acts on the gain (K~ = K F, 6.4) or, as the
  // alternative of 6.4, inflates R_ii by 1/f_i^2 with the optimal gain.
  const Mat3 rPrev = m_r;  // R_{k-1}
  Mat3 rUsed = m_r;
  Vec3 gainWeights = f;
  if (m_oekf.inflateNoise) {
    for (int i = 0; i < 3; ++i) rUsed(i, i) /= f(i) * f(i);
    gainWeights = Vec3::Ones();
  }
  const ConsiderSet c = considerSet();
  const Vec15 dx = m_core.update<3>(v, kVel, rUsed, gainWeights, &c);
  // 15: simplified Sage-Husa, residual form (5.2) [I-6], frozen on faults and
  // at the first updates of a stance (8.1).
  if (m_oekf.sageHusa && !diverged && !outlier &&
      ctx.stanceSamples >= static_cast<std::size_t>(std::max(0, m_oekf.skipFirstUpdates))) {
    const double d = (1.0 - m_oekf.b) / (1.0 - std::pow(m_oekf.b, static_cast<double>(m_kR + 1)));
    ++m_kR;
    const Vec3 e = v - dx.segment<3>(kIdxV);           // e = (I - H K~) v
    const Vec3 hph = m_core.hpht<3>(kVel).diagonal();  // H P_k H^T (posterior)
    for (int i = 0; i < 3; ++i) {                      // diagonal only, clamped (5.3)
      const double ri = (1.0 - d) * m_r(i, i) + d * (e(i) * e(i) + hph(i));
      m_r(i, i) = std::clamp(ri, m_oekf.rMin, m_oekf.rMax);
    }
  }
  m_info.updated = true;
  m_info.innovation = v;
  m_info.weights = f;
  m_info.fading = mu;
  m_info.rDiag = rPrev.diagonal();
  m_info.outlier = outlier;
  m_info.diverged = diverged;
}

}  // namespace footnav
