// Every parameter of every stage, one plain struct per stage, with the seed
// paper's (or algorithms.md's) defaults and units. Each member has one row in
// the parameter table (nav/param_table.cpp: JSON key, unit, range, help), from
// which the JSON that `footnav-cli --config` reads (nav/config_json.hpp), the
// settings dialog, the PDF report and `footnav-cli params` are made. A new
// member needs its row there. Section numbers refer to docs/algorithms.md.
#pragma once

#include "nav/types.hpp"

#include <string>

namespace footnav {

/// Initial alignment from the first still seconds (1.3).
struct AlignmentConfig {
  double maxSeconds = 2.0;      ///< s, longest still interval averaged
  double minSeconds = 0.2;      ///< s, shortest; less than this and the walk starts moving
  double motionGyro = 0.5;      ///< rad/s, |w| above which the module is no longer still
  bool gyroBias = true;         ///< take the still gyro mean as the initial gyro bias
  double declinationDeg = 0.0;  ///< magnetic declination D, east positive
  /// The still window ends where a 25 ms mean of |w - median| exceeds
  /// quietSigma robust spreads of its first part (0: use the whole window)...
  double quietSigma = 6.0;
  double quietFloor = 0.01;         ///< rad/s, ...and never below this
  double quietGuardSeconds = 0.05;  ///< s, dropped before that onset
};

/// PI complementary (Mahony) attitude fusion, seed paper 2.1.4 (3.2-3.4).
struct FusionConfig {
  double kp = 1.0;              ///< 1/s, proportional gain (Kp ~ 1/tau)
  double ki = 0.02;             ///< 1/s^2, integral gain
  double integralMax = 0.05;    ///< rad/s, anti-windup clamp of the integral term
  double accGate = 0.5;         ///< m/s^2, accel correction only if ||f|-g| < accGate
  double gyroGate = 0.5;        ///< rad/s, and |w| < gyroGate
  bool stanceOnly = true;       ///< accel correction only in detected stance (3.3)
  bool useMagnetometer = true;  ///< yaw correction from the tilt-compensated magnetometer
  double magWeight = 1.0;       ///< w_m
};

enum class DetectorType { MultiCondition, Shoe };

/// Zero-velocity detector (4.1 multi-condition, seed paper eqs. 6-9; 4.2 SHOE).
/// Windows are in seconds so one setting serves 60 Hz to 1 kHz.
struct DetectorConfig {
  DetectorType type = DetectorType::MultiCondition;
  double accMin = 9.0;           ///< m/s^2, T_a,min (C1)
  double accMax = 11.0;          ///< m/s^2, T_a,max (C1)
  double varianceWindow = 0.15;  ///< s, centred window of the |a| variance (n = 15 at 100 Hz)
  double accVarMax = 0.15;       ///< (m/s^2)^2, T_sigma_a (C2); adaptive tau widens it per walk
  double gyroMax = 0.25;         ///< rad/s, T_w (C3); paper 50 deg/s, see docs/decisions.md
  double medianWindow = 0.11;    ///< s, median filter of the binary decision (11 at 100 Hz)
  double minStance = 0.05;       ///< s, shorter stance runs are dropped
  // SHOE / GLRT (Skog et al. 2010)
  double shoeWindow = 0.03;                ///< s, W (3 samples at 100 Hz)
  double shoeSigmaAcc = 0.01;              ///< m/s^2, detector weight sigma_a
  double shoeSigmaGyro = 0.1 * kDegToRad;  ///< rad/s, detector weight sigma_w
  double shoeGamma = 3e4;                  ///< threshold gamma
  // Adaptation (docs/decisions.md "Adaptive stance detection"). Each
  // condition is scaled to a ratio r (r < 1: the condition holds; SHOE: the
  // square root of T / gamma), the statistic is s = max of them and a sample
  // is stance while s < tau. tau = 1 is the fixed detector above. A walking
  // foot is still once in every stride, so tau follows the quietest
  // adaptQuietSeconds of the last adaptWindow: tau = clamp(adaptGain x that
  // level, 1, adaptMax). Normal walking stays at tau = 1; a run or a
  // shock-ringing IMU whose foot-flat never meets the fixed thresholds raises it.
  bool adaptive = true;
  double adaptWindow = 1.6;         ///< s, searched for the quietest window (>= one stride)
  double adaptQuietSeconds = 0.05;  ///< s, length of that quietest window
  double adaptGain = 2.0;           ///< tau over the quiet level
  double adaptMax = 6.0;            ///< largest adapted tau
  /// Stance watchdog: while the IMU shows gait (peak |w| of the last
  /// adaptWindow above gaitGyro) but no stance was accepted for
  /// watchdogStrides stride periods, tau is raised by watchdogBoost (again
  /// every half period, up to watchdogMax); it relaxes as stances return.
  bool watchdog = true;
  double watchdogStrides = 1.5;
  double watchdogBoost = 1.3;
  double watchdogMax = 8.0;
  double gaitGyro = 1.5;  ///< rad/s, a swing's rate: below it the foot is not walking
  /// s, the shortest foot-flat the watchdog looks for (0: off). When it has
  /// acted twice with no stance between (a run, a fast walk whose flat is
  /// shorter than the windows), the variance and median windows shrink to a
  /// third of this and the shortest stance to this, until the full windows
  /// find stance again (docs/decisions.md "Short stances").
  double watchdogShortStance = 0.03;
};

/// Continuous-time noise densities of the error-state model (2.2).
struct ProcessNoise {
  double accNoise = 0.1;  ///< m/s^2/sqrt(Hz), sigma_a (real feet: shock, vibration; decisions.md)
  double gyroNoise = 8.7e-4;  ///< rad/s/sqrt(Hz), sigma_g
  double accBiasWalk = 1e-4;  ///< m/s^2/sqrt(s), sigma_ba
  /// rad/s/sqrt(s), sigma_bg: a consumer MEMS part warming up (the
  /// simulator's consumer grade; docs/decisions.md "Gyro bias walk")
  double gyroBiasWalk = 1e-4;
};

/// Initial covariance (std) of the error state (2.2).
struct InitialUncertainty {
  double position = 1e-5;    ///< m
  double velocity = 1e-5;    ///< m/s
  double attitudeDeg = 0.1;  ///< deg (roll, pitch, yaw)
  double accBias = 0.3;      ///< m/s^2
  double gyroBiasDeg = 0.3;  ///< deg/s
};

/// The fixed-R ZUPT error-state filter, the seed paper's "KF" (2.3-2.5).
struct KfConfig {
  ProcessNoise noise;
  InitialUncertainty initial;
  double sigmaZupt = 0.01;  ///< m/s, sigma_zv of the zero-velocity measurement
  /// Yaw and the vertical gyro bias as Schmidt consider states of the
  /// zero-velocity (and position-hold) update: ZUPT sees them only through
  /// the swing's accelerations, where unmodelled motion of a real foot would
  /// be read as heading error (docs/decisions.md). Magnetometer heading and
  /// ZARU still correct them.
  bool headingConsider = false;
  bool positionHold = false;        ///< stance position hold pseudo-measurement [I-2]
  double sigmaPositionHold = 0.01;  ///< m
  /// Zero angular-rate update in stance, only while the bias-corrected rate
  /// is below zaruGyroMax: the detector's own gate (|w| < 0.87 rad/s) lets
  /// real rotation through, which ungated ZARU feeds into the bias.
  bool zaru = true;
  double sigmaZaru = 0.1;     ///< rad/s
  double zaruGyroMax = 0.02;  ///< rad/s, |w - b_g| below which the foot is not turning (0: no gate)
  double zaruHz = 20.0;       ///< ZARU updates per second, each of the mean rate (0: every sample)
  double innovationClip = 0.0;  ///< |v_i| limit in units of sqrt(S_ii); 0 = off (KF: off)
};

/// The OEKF's additions (5-8); with every switch off it is the KF.
struct OekfConfig {
  bool sageHusa = true;         ///< simplified Sage-Husa R estimation (5.2)
  double b = 0.97;              ///< forgetting factor b of d_k
  double rMin = 0.005 * 0.005;  ///< (m/s)^2, lower clamp of R diagonal
  double rMax = 0.02 * 0.02;    ///< (m/s)^2, upper clamp (tight near sigma_zv, 8.1)
  int skipFirstUpdates = 3;     ///< updates at the start of a stance not used for R (8.1)
  bool outlierTest = true;      ///< innovation orthogonality test + activation weight (6)
  /// How the activation weight f_i acts (6.4): false = on the gain, K~ = K F
  /// (the innovation clipped to the gate, a Huber limiter); true = R_ii / f_i^2
  /// with the optimal gain, which lets a wrong zero-velocity measurement
  /// (a skidding foot) pull the state less the further off it is.
  bool inflateNoise = true;
  double kappa = 3.0;          ///< gate in sigmas: epsilon_i = (kappa^2 - 1) G_i
  bool divergenceTest = true;  ///< covariance matching + strong tracking (7)
  /// Reserve coefficient of the divergence test (7.1). With clipping at kappa
  /// the weighted innovation obeys v~^T v~ <= kappa^2 tr(S), so lambda must lie
  /// in ((kappa^2 + m - 1)/m, kappa^2) = (3.67, 9) for m = 3 for the test to
  /// fire at all: 7 fires when the whole innovation vector is off (divergence),
  /// never on a single clipped component (an outlier). The default is
  /// algorithms.md 8's 10, which with kappa = 3 never fires: measured on the
  /// robustness suite, the fading it triggers at stance onsets made the OEKF
  /// worse than the KF (docs/decisions.md "The divergence test's fading").
  double lambda = 10.0;
  double rho = 0.95;              ///< forgetting of the innovation covariance V_k
  double beta = 1.0;              ///< softening factor
  double muMax = 10.0;            ///< cap of the fading factor
  bool fadeVelocityOnly = true;   ///< fade the velocity block only (else p, v, roll, pitch)
  bool trustOnDivergence = true;  ///< on divergence use the unclipped innovation (weights 1)
  /// Slide test (our addition, docs/decisions.md): a run of clipped
  /// innovations that grew out of accepted ones, in a stance that began with
  /// an accepted update, is the foot sliding, not the filter drifting. The
  /// OEKF then rolls back to the run's start and coasts on the INS (no
  /// zero-velocity update) until the innovation is back inside the gate.
  bool slideTest = true;
  double slideOnsetSeconds = 0.03;  ///< s, window n of the updates tested
  /// Sum of the window's innovations, in its sigmas, that makes a slide. The
  /// test runs at every stance sample, so it must be far above the gate.
  double slideSigma = 6.0;
  double slideMaxSeconds = 0.4;  ///< s, the longest coast; then updates resume
  double slideAcc = 0.5;         ///< m/s^2, horizontal acceleration that shows the foot moving
  double slideRefractorySeconds = 2.0;  ///< s, no second slide called within this of one
};

/// Magnetometer heading aiding in stance for KF and OEKF (2.3), gated so that
/// indoor disturbances cannot drag the heading.
struct MagAidingConfig {
  bool enabled = true;              ///< only acts when the log has a magnetometer
  double sigmaDeg = 5.0;            ///< deg, heading measurement noise
  double fieldTolerance = 0.1;      ///< relative |m| deviation from the reference allowed
  double dipToleranceDeg = 5.0;     ///< deg, dip deviation from the reference allowed
  double innovationGateDeg = 20.0;  ///< deg, larger heading innovations (and > 3 sigma) refused
  double minStanceSeconds = 0.1;    ///< s, aid only after the stance has lasted this long
  /// s: when every heading for this long (and at least 10) was refused by
  /// the innovation gate, the filter's yaw is taken to be lost, not the
  /// field disturbed, and the next heading is taken (0: never).
  double recoverySeconds = 5.0;
};

/// Optional prefilter of the raw signals (section 10 and the analysis issue).
struct PrefilterConfig {
  bool enabled = false;  ///< off by default (see README for the measurement)
  std::string wavelet = "db6";
  int level = 3;  ///< J <= 3 for walking data (I-13)
  std::string threshold = "rigrsure";
  bool soft = true;
  std::string scaling = "mln";
  double blockSeconds = 2.56;  ///< s, sliding block of the live variant
};

/// Impulse rejection (nav/analysis/impulse.hpp): a sample between two still
/// ones that stands off their mean by more than acc or gyro is a glitch.
struct ImpulseConfig {
  bool enabled = true;
  double stillAcc = 1.0;   ///< m/s^2, | |a| - g | of a still neighbour
  double stillGyro = 0.5;  ///< rad/s, |w| of a still neighbour
  double acc = 5.0;        ///< m/s^2, departure that makes an impulse
  double gyro = 1.0;       ///< rad/s
};

struct PipelineConfig {
  double gravity = kStandardGravity;  ///< m/s^2, same g in detector and mechanization
  AlignmentConfig alignment;
  FusionConfig fusion;
  DetectorConfig detector;
  KfConfig kf;
  OekfConfig oekf;
  MagAidingConfig magAiding;
  PrefilterConfig prefilter;
  ImpulseConfig impulse;
  /// A step whose dt lies outside [dtMinFactor, dtMaxFactor] x the nominal
  /// period is counted as irregular (jitter, lost samples). It is integrated
  /// with the dt the module's clock gives: lost samples widen dt, they are
  /// never invented (architecture: Time).
  double dtMinFactor = 0.5;
  double dtMaxFactor = 2.0;
  double maxStepSeconds = 0.5;  ///< s, a longer step (short of a gap) is integrated as this
  /// Integrate with the sensor's regular clock behind the time stamps: each
  /// step is the whole number of nominal periods nearest to the stamps' step,
  /// the clock's phase following the stamps' mean, so jitter is left out and
  /// lost samples kept (SampleClock, docs/decisions.md "A regular sensor
  /// clock"). Off: the stamps' own steps.
  bool regularClock = true;
  /// A step longer than this is a gap in the data (lost rows, a NaN block, a
  /// time jump, a reconnect): never integrated. Every estimator holds its
  /// state until the next stance, then resumes there with the displacement
  /// of its pre-gap walking velocity over the gap and its covariance widened
  /// by what the gap could hide (docs/decisions.md "Gaps").
  double gapSeconds = 0.1;
  double gapSpeedSigma = 0.3;    ///< m/s, walking-speed uncertainty over a gap
  double gapYawRateSigma = 0.5;  ///< rad/s, heading uncertainty gained per second of gap
};

}  // namespace footnav
