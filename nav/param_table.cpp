#include "nav/param_table.hpp"

#include "nav/analysis/wavelet.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

namespace footnav {
namespace {

// lupdate reads this file (translations/CMakeLists.txt): it takes
// FOOTNAV_TR_CONTEXT for Q_DECLARE_TR_FUNCTIONS, so each text in tr() below is a
// message of the context kParamTextContext. Here tr() is the English text.
#define FOOTNAV_TR_CONTEXT(context)

/// Builds the rows page by page; each row names its member once, through an
/// accessor that serves both the const read and the write.
class ParamRows {
  FOOTNAV_TR_CONTEXT(footnav::ParamTable)

 public:
  std::vector<Param> build();

 private:
  static const char* tr(const char* english) { return english; }

  void page(const char* title) {
    m_page = title;
    m_section = "";
  }
  void section(const char* title) { m_section = title; }

  template <typename Ref>
  void real(const char* key, const char* label, const char* unit, const char* help, Ref ref,
            double lo, double hi) {
    Param& p = add<double>(key, ParamKind::Real, label, unit, help, ref);
    p.min = lo;
    p.max = hi;
  }
  template <typename Ref>
  void integer(const char* key, const char* label, const char* unit, const char* help, Ref ref,
               int lo, int hi) {
    Param& p = add<int>(key, ParamKind::Integer, label, unit, help, ref);
    p.min = lo;
    p.max = hi;
  }
  template <typename Ref>
  void flag(const char* key, const char* label, const char* help, Ref ref) {
    add<bool>(key, ParamKind::Flag, label, "", help, ref);
  }
  /// A string member with a fixed set of values.
  template <typename Ref>
  void choice(const char* key, const char* label, const char* help, Ref ref,
              const std::vector<ParamChoice>& choices) {
    add<std::string>(key, ParamKind::Choice, label, "", help, ref).choices = choices;
  }
  /// An enum member, written in the JSON as the string of its choice.
  template <typename E, std::size_t N, typename Ref>
  void enumeration(const char* key, const char* label, const char* help, Ref ref,
                   std::array<std::pair<E, ParamChoice>, N> values) {
    Param& p = row(key, ParamKind::Choice, label, "", help);
    for (const auto& v : values) p.choices.push_back(v.second);
    p.get = [ref, values](const PipelineConfig& c) -> ParamValue {
      for (const auto& [e, ch] : values) {
        if (e == ref(c)) return ch.value;
      }
      return values.front().second.value;
    };
    p.set = [ref, values](PipelineConfig& c, const ParamValue& v) {
      for (const auto& [e, ch] : values) {
        if (ch.value == std::get<std::string>(v)) ref(c) = e;
      }
    };
  }

  template <typename T, typename Ref>
  Param& add(const char* key, ParamKind kind, const char* label, const char* unit, const char* help,
             Ref ref) {
    Param& p = row(key, kind, label, unit, help);
    p.get = [ref](const PipelineConfig& c) -> ParamValue {
      return ParamValue(std::in_place_type<T>, ref(c));
    };
    p.set = [ref](PipelineConfig& c, const ParamValue& v) { ref(c) = std::get<T>(v); };
    return p;
  }
  Param& row(const char* key, ParamKind kind, const char* label, const char* unit,
             const char* help) {
    Param& p = m_rows.emplace_back();
    p.key = key;
    p.kind = kind;
    p.label = label;
    p.unit = unit;
    p.help = help;
    p.page = m_page;
    p.section = m_section;
    return p;
  }

  std::vector<Param> m_rows;
  const char* m_page = "";
  const char* m_section = "";
};

std::vector<Param> ParamRows::build() {
  constexpr double kBig = 1e12;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  page(tr("General"));
  section(tr("Time and gravity"));
  real(
      "gravity", tr("Gravity g"), tr("m/s²"),
      tr("Local gravity, the same value in the detector and the mechanization."),
      [](auto& c) -> auto& { return c.gravity; }, 1.0, 100.0);
  real(
      "dtMinFactor", tr("Irregular step below"), tr("× period"),
      tr("A step shorter than this many nominal periods is counted as irregular."),
      [](auto& c) -> auto& { return c.dtMinFactor; }, 0.0, 1.0);
  real(
      "dtMaxFactor", tr("Irregular step above"), tr("× period"),
      tr("A step longer than this many nominal periods is counted as irregular (lost samples)."),
      [](auto& c) -> auto& { return c.dtMaxFactor; }, 1.0, 1000.0);
  real(
      "maxStepSeconds", tr("Longest integrated step"), tr("s"),
      tr("A longer step, short of a gap, is integrated as this long."),
      [](auto& c) -> auto& { return c.maxStepSeconds; }, 1e-3, 60.0);
  flag(
      "regularClock", tr("Regular sensor clock"),
      tr("Integrate whole periods of the sensor's clock behind the time stamps: jitter left out, "
         "lost samples kept."),
      [](auto& c) -> auto& { return c.regularClock; });
  real(
      "gapSeconds", tr("Gap in the data"), tr("s"),
      tr("A longer step (lost rows, a reconnect) is never integrated: the estimators hold until "
         "the next stance and resume there."),
      [](auto& c) -> auto& { return c.gapSeconds; }, 1e-3, 60.0);
  real(
      "gapSpeedSigma", tr("Gap speed uncertainty"), tr("m/s"),
      tr("Walking-speed uncertainty that widens the position covariance over a gap."),
      [](auto& c) -> auto& { return c.gapSpeedSigma; }, 0.0, 10.0);
  real(
      "gapYawRateSigma", tr("Gap heading uncertainty"), tr("rad/s"),
      tr("Heading uncertainty gained per second of gap."),
      [](auto& c) -> auto& { return c.gapYawRateSigma; }, 0.0, 10.0);
  section(tr("Initial alignment"));
  real(
      "alignment.maxSeconds", tr("Longest still interval"), tr("s"),
      tr("At most this much of the first still period is averaged for roll, pitch and bias."),
      [](auto& c) -> auto& { return c.alignment.maxSeconds; }, 0.01, 600.0);
  real(
      "alignment.minSeconds", tr("Shortest still interval"), tr("s"),
      tr("With less stillness than this the walk starts moving without a full alignment."),
      [](auto& c) -> auto& { return c.alignment.minSeconds; }, 0.0, 600.0);
  real(
      "alignment.motionGyro", tr("Motion threshold"), tr("rad/s"),
      tr("An angular rate above this ends the initial still period."),
      [](auto& c) -> auto& { return c.alignment.motionGyro; }, 0.0, 100.0);
  flag(
      "alignment.gyroBias", tr("Initial gyro bias from stillness"),
      tr("Take the mean gyro reading of the still period as the initial gyro bias."),
      [](auto& c) -> auto& { return c.alignment.gyroBias; });
  real(
      "alignment.declinationDeg", tr("Magnetic declination"), tr("deg"),
      tr("Angle from true to magnetic north, east positive; turns magnetic heading into true."),
      [](auto& c) -> auto& { return c.alignment.declinationDeg; }, -180.0, 180.0);
  real(
      "alignment.quietSigma", tr("Quiet start test"), tr("σ"),
      tr("The still window ends where the rate leaves this many spreads of its first part (0: "
         "the whole window)."),
      [](auto& c) -> auto& { return c.alignment.quietSigma; }, 0.0, 1000.0);
  real(
      "alignment.quietFloor", tr("Quiet start floor"), tr("rad/s"),
      tr("The quiet start test never fires below this rate deviation."),
      [](auto& c) -> auto& { return c.alignment.quietFloor; }, 0.0, 10.0);
  real(
      "alignment.quietGuardSeconds", tr("Quiet start guard"), tr("s"),
      tr("Dropped before the first motion the quiet start test finds."),
      [](auto& c) -> auto& { return c.alignment.quietGuardSeconds; }, 0.0, 10.0);
  page(tr("Attitude fusion"));
  real(
      "fusion.kp", tr("Proportional gain Kp"), tr("1/s"),
      tr("Mahony filter proportional gain, about 1 / time constant of the correction."),
      [](auto& c) -> auto& { return c.fusion.kp; }, 0.0, 1000.0);
  real(
      "fusion.ki", tr("Integral gain Ki"), tr("1/s²"),
      tr("Mahony filter integral gain: how fast the gyro bias estimate follows."),
      [](auto& c) -> auto& { return c.fusion.ki; }, 0.0, 1000.0);
  real(
      "fusion.integralMax", tr("Integral clamp"), tr("rad/s"),
      tr("Anti-windup limit of the integral (gyro bias) term."),
      [](auto& c) -> auto& { return c.fusion.integralMax; }, 0.0, 10.0);
  real(
      "fusion.accGate", tr("Accelerometer gate"), tr("m/s²"),
      tr("Correct from the accelerometer only while ||f| − g| is below this."),
      [](auto& c) -> auto& { return c.fusion.accGate; }, 0.0, 100.0);
  real(
      "fusion.gyroGate", tr("Gyroscope gate"), tr("rad/s"),
      tr("And only while the angular rate is below this."),
      [](auto& c) -> auto& { return c.fusion.gyroGate; }, 0.0, 100.0);
  flag(
      "fusion.stanceOnly", tr("Correct in stance only"),
      tr("Apply the accelerometer correction only when the detector says the foot is still."),
      [](auto& c) -> auto& { return c.fusion.stanceOnly; });
  flag(
      "fusion.useMagnetometer", tr("Use the magnetometer"),
      tr("Correct yaw from the tilt-compensated magnetometer where the log has one."),
      [](auto& c) -> auto& { return c.fusion.useMagnetometer; });
  real(
      "fusion.magWeight", tr("Magnetometer weight"), "",
      tr("Weight w_m of the magnetometer's yaw correction."),
      [](auto& c) -> auto& { return c.fusion.magWeight; }, 0.0, 100.0);
  page(tr("Detector"));
  enumeration<DetectorType, 2>(
      "detector.type", tr("Detector"), tr("Which zero-velocity detector decides stance."),
      [](auto& c) -> auto& { return c.detector.type; },
      {{{DetectorType::MultiCondition, {"multi-condition", tr("Multi-condition (C1–C3)")}},
        {DetectorType::Shoe, {"shoe", tr("SHOE (GLRT)")}}}});
  section(tr("Multi-condition detector"));
  real(
      "detector.accMin", tr("|a| lower bound T_a,min"), tr("m/s²"),
      tr("Condition C1: stance needs the specific force magnitude above this."),
      [](auto& c) -> auto& { return c.detector.accMin; }, 0.0, 100.0);
  real(
      "detector.accMax", tr("|a| upper bound T_a,max"), tr("m/s²"),
      tr("Condition C1: and below this."), [](auto& c) -> auto& { return c.detector.accMax; }, 0.0,
      100.0);
  real(
      "detector.varianceWindow", tr("Variance window"), tr("s"),
      tr("Length of the centred window over which the |a| variance is taken."),
      [](auto& c) -> auto& { return c.detector.varianceWindow; }, 0.0, 10.0);
  real(
      "detector.accVarMax", tr("|a| variance threshold T_σa"), tr("(m/s²)²"),
      tr("Condition C2: stance needs the windowed variance of |a| below this."),
      [](auto& c) -> auto& { return c.detector.accVarMax; }, 0.0, 1000.0);
  real(
      "detector.gyroMax", tr("Angular rate threshold T_ω"), tr("rad/s"),
      tr("Condition C3: stance needs |ω| below this (0.87 rad/s = 50 deg/s)."),
      [](auto& c) -> auto& { return c.detector.gyroMax; }, 0.0, 100.0);
  real(
      "detector.medianWindow", tr("Median filter window"), tr("s"),
      tr("The binary stance decision is median-filtered over this long."),
      [](auto& c) -> auto& { return c.detector.medianWindow; }, 0.0, 10.0);
  real(
      "detector.minStance", tr("Shortest stance"), tr("s"),
      tr("Stance runs shorter than this are dropped."),
      [](auto& c) -> auto& { return c.detector.minStance; }, 0.0, 10.0);
  section(tr("SHOE detector"));
  real(
      "detector.shoeWindow", tr("SHOE window W"), tr("s"),
      tr("Length of the window of the generalised likelihood ratio test."),
      [](auto& c) -> auto& { return c.detector.shoeWindow; }, 0.0, 10.0);
  real(
      "detector.shoeSigmaAcc", tr("SHOE σ_a"), tr("m/s²"),
      tr("Accelerometer noise weight of the SHOE statistic."),
      [](auto& c) -> auto& { return c.detector.shoeSigmaAcc; }, 0.0, 100.0);
  real(
      "detector.shoeSigmaGyro", tr("SHOE σ_ω"), tr("rad/s"),
      tr("Gyroscope noise weight of the SHOE statistic (0.1 deg/s by default)."),
      [](auto& c) -> auto& { return c.detector.shoeSigmaGyro; }, 0.0, 100.0);
  real(
      "detector.shoeGamma", tr("SHOE threshold γ"), "",
      tr("Stance while the SHOE statistic stays below this."),
      [](auto& c) -> auto& { return c.detector.shoeGamma; }, 0.0, kBig);
  section(tr("Adaptive threshold"));
  flag(
      "detector.adaptive", tr("Adapt to the walk"),
      tr("Scale the thresholds by tau from the quietest window of the last stride."),
      [](auto& c) -> auto& { return c.detector.adaptive; });
  real(
      "detector.adaptWindow", tr("Adaptation window"), tr("s"),
      tr("Searched for the quietest window; at least one stride."),
      [](auto& c) -> auto& { return c.detector.adaptWindow; }, 0.01, 60.0);
  real(
      "detector.adaptQuietSeconds", tr("Quietest window"), tr("s"),
      tr("Length of the quietest window whose level sets tau."),
      [](auto& c) -> auto& { return c.detector.adaptQuietSeconds; }, 0.001, 10.0);
  real(
      "detector.adaptGain", tr("Adaptation gain"), tr("×"),
      tr("tau = this times the quiet level (never below 1)."),
      [](auto& c) -> auto& { return c.detector.adaptGain; }, 0.0, 100.0);
  real(
      "detector.adaptMax", tr("Largest adapted tau"), tr("×"),
      tr("The adapted thresholds never exceed this many times the fixed ones."),
      [](auto& c) -> auto& { return c.detector.adaptMax; }, 1.0, 1000.0);
  flag(
      "detector.watchdog", tr("Stance watchdog"),
      tr("Raise tau while the foot walks without an accepted stance."),
      [](auto& c) -> auto& { return c.detector.watchdog; });
  real(
      "detector.watchdogStrides", tr("Watchdog after"), tr("strides"),
      tr("Stride periods without stance before the watchdog acts."),
      [](auto& c) -> auto& { return c.detector.watchdogStrides; }, 0.1, 100.0);
  real(
      "detector.watchdogBoost", tr("Watchdog boost"), tr("×"),
      tr("Factor tau is raised by at each action."),
      [](auto& c) -> auto& { return c.detector.watchdogBoost; }, 1.0, 100.0);
  real(
      "detector.watchdogMax", tr("Watchdog largest tau"), tr("×"),
      tr("The watchdog never raises tau above this."),
      [](auto& c) -> auto& { return c.detector.watchdogMax; }, 1.0, 1000.0);
  real(
      "detector.gaitGyro", tr("Gait rate"), tr("rad/s"),
      tr("Peak rate of the last window above which the foot is taken to be walking."),
      [](auto& c) -> auto& { return c.detector.gaitGyro; }, 0.0, 1000.0);
  real(
      "detector.watchdogShortStance", tr("Shortest stance the watchdog seeks"), tr("s"),
      tr("After two watchdog actions without stance the windows shrink to find a flat this short "
         "(a run); 0 turns this off."),
      [](auto& c) -> auto& { return c.detector.watchdogShortStance; }, 0.0, 1.0);
  page(tr("KF"));
  section(tr("Process noise densities"));
  real(
      "kf.noise.accNoise", tr("Accelerometer noise σ_a"), tr("m/s²/√Hz"),
      tr("White noise density of the specific force."),
      [](auto& c) -> auto& { return c.kf.noise.accNoise; }, 0.0, kInf);
  real(
      "kf.noise.gyroNoise", tr("Gyroscope noise σ_g"), tr("rad/s/√Hz"),
      tr("White noise density of the angular rate."),
      [](auto& c) -> auto& { return c.kf.noise.gyroNoise; }, 0.0, kInf);
  real(
      "kf.noise.accBiasWalk", tr("Accelerometer bias walk σ_ba"), tr("m/s²/√s"),
      tr("Random-walk density of the accelerometer bias."),
      [](auto& c) -> auto& { return c.kf.noise.accBiasWalk; }, 0.0, kInf);
  real(
      "kf.noise.gyroBiasWalk", tr("Gyroscope bias walk σ_bg"), tr("rad/s/√s"),
      tr("Random-walk density of the gyroscope bias."),
      [](auto& c) -> auto& { return c.kf.noise.gyroBiasWalk; }, 0.0, kInf);
  section(tr("Initial uncertainty (standard deviations)"));
  real(
      "kf.initial.position", tr("Position"), tr("m"), tr("Initial position uncertainty."),
      [](auto& c) -> auto& { return c.kf.initial.position; }, 0.0, kInf);
  real(
      "kf.initial.velocity", tr("Velocity"), tr("m/s"), tr("Initial velocity uncertainty."),
      [](auto& c) -> auto& { return c.kf.initial.velocity; }, 0.0, kInf);
  real(
      "kf.initial.attitudeDeg", tr("Attitude"), tr("deg"),
      tr("Initial roll, pitch and yaw uncertainty."),
      [](auto& c) -> auto& { return c.kf.initial.attitudeDeg; }, 0.0, 360.0);
  real(
      "kf.initial.accBias", tr("Accelerometer bias"), tr("m/s²"),
      tr("Initial accelerometer bias uncertainty."),
      [](auto& c) -> auto& { return c.kf.initial.accBias; }, 0.0, kInf);
  real(
      "kf.initial.gyroBiasDeg", tr("Gyroscope bias"), tr("deg/s"),
      tr("Initial gyroscope bias uncertainty."),
      [](auto& c) -> auto& { return c.kf.initial.gyroBiasDeg; }, 0.0, kInf);
  section(tr("Measurements"));
  real(
      "kf.sigmaZupt", tr("Zero-velocity noise σ_zv"), tr("m/s"),
      tr("Standard deviation of the zero-velocity measurement in stance."),
      [](auto& c) -> auto& { return c.kf.sigmaZupt; }, 0.0, kInf);
  flag(
      "kf.positionHold", tr("Position hold in stance"),
      tr("Add a pseudo-measurement that the foot does not move during a stance."),
      [](auto& c) -> auto& { return c.kf.positionHold; });
  real(
      "kf.sigmaPositionHold", tr("Position hold noise"), tr("m"),
      tr("Standard deviation of the position hold pseudo-measurement."),
      [](auto& c) -> auto& { return c.kf.sigmaPositionHold; }, 0.0, kInf);
  flag(
      "kf.headingConsider", tr("Heading as consider state"),
      tr("Zero-velocity updates leave yaw and the vertical gyro bias alone (Schmidt)."),
      [](auto& c) -> auto& { return c.kf.headingConsider; });
  flag(
      "kf.zaru", tr("Zero angular-rate update"),
      tr("In stance, also measure that the angular rate is zero (observes the gyro bias)."),
      [](auto& c) -> auto& { return c.kf.zaru; });
  real(
      "kf.sigmaZaru", tr("Zero angular-rate noise"), tr("rad/s"),
      tr("Standard deviation of the zero angular-rate measurement."),
      [](auto& c) -> auto& { return c.kf.sigmaZaru; }, 0.0, kInf);
  real(
      "kf.zaruGyroMax", tr("Zero angular-rate gate"), tr("rad/s"),
      tr("Only while the bias-corrected rate is below this (the foot not turning); 0 always."),
      [](auto& c) -> auto& { return c.kf.zaruGyroMax; }, 0.0, 1000.0);
  real(
      "kf.zaruHz", tr("Zero angular-rate updates"), tr("Hz"),
      tr("Accepted samples are averaged into this many updates a second; 0 updates at each."),
      [](auto& c) -> auto& { return c.kf.zaruHz; }, 0.0, 100000.0);
  real(
      "kf.innovationClip", tr("Innovation clip"), tr("σ"),
      tr("Limit |v_i| to this many sqrt(S_ii); 0 turns clipping off (the paper's KF)."),
      [](auto& c) -> auto& { return c.kf.innovationClip; }, 0.0, 1000.0);
  page(tr("OEKF"));
  section(tr("Adaptive measurement noise (Sage-Husa)"));
  flag(
      "oekf.sageHusa", tr("Estimate R (Sage-Husa)"),
      tr("Estimate the zero-velocity noise R from the innovations."),
      [](auto& c) -> auto& { return c.oekf.sageHusa; });
  real(
      "oekf.b", tr("Forgetting factor b"), "",
      tr("Forgetting factor of the weights d_k; closer to 1 remembers longer."),
      [](auto& c) -> auto& { return c.oekf.b; }, 0.0, 1.0);
  real(
      "oekf.rMin", tr("R lower clamp"), tr("(m/s)²"),
      tr("The estimated R diagonal never goes below this."),
      [](auto& c) -> auto& { return c.oekf.rMin; }, 0.0, kInf);
  real(
      "oekf.rMax", tr("R upper clamp"), tr("(m/s)²"),
      tr("The estimated R diagonal never goes above this."),
      [](auto& c) -> auto& { return c.oekf.rMax; }, 0.0, kInf);
  integer(
      "oekf.skipFirstUpdates", tr("Updates skipped per stance"), tr("updates"),
      tr("The first updates of each stance are not used to estimate R."),
      [](auto& c) -> auto& { return c.oekf.skipFirstUpdates; }, 0, 1000);
  section(tr("Outlier test"));
  flag(
      "oekf.outlierTest", tr("Outlier test"),
      tr("Innovation orthogonality test with an activation weight per component."),
      [](auto& c) -> auto& { return c.oekf.outlierTest; });
  flag(
      "oekf.inflateNoise", tr("Weight acts on R"),
      tr("On: R_ii / f_i² with the optimal gain; off: the gain is scaled (a Huber limiter)."),
      [](auto& c) -> auto& { return c.oekf.inflateNoise; });
  real(
      "oekf.kappa", tr("Gate κ"), tr("σ"),
      tr("Outlier gate in standard deviations: ε_i = (κ² − 1) G_i."),
      [](auto& c) -> auto& { return c.oekf.kappa; }, 0.0, 1000.0);
  section(tr("Divergence test and strong tracking"));
  flag(
      "oekf.divergenceTest", tr("Divergence test"),
      tr("Covariance matching test; on divergence the covariance is faded."),
      [](auto& c) -> auto& { return c.oekf.divergenceTest; });
  real(
      "oekf.lambda", tr("Reserve coefficient λ"), "",
      tr("Divergence when vᵀv > λ tr(S); must lie between (κ² + 2)/3 and κ² to fire."),
      [](auto& c) -> auto& { return c.oekf.lambda; }, 0.0, 1e6);
  real(
      "oekf.rho", tr("Forgetting factor ρ"), "", tr("Forgetting of the innovation covariance V_k."),
      [](auto& c) -> auto& { return c.oekf.rho; }, 0.0, 1.0);
  real(
      "oekf.beta", tr("Softening factor β"), "",
      tr("Softening factor of the fading factor; larger fades less."),
      [](auto& c) -> auto& { return c.oekf.beta; }, 0.0, 1e6);
  real(
      "oekf.muMax", tr("Fading factor cap μ_max"), "", tr("The fading factor never exceeds this."),
      [](auto& c) -> auto& { return c.oekf.muMax; }, 1.0, 1e6);
  flag(
      "oekf.fadeVelocityOnly", tr("Fade velocity only"),
      tr("Fade the velocity block only; off fades position, velocity, roll and pitch."),
      [](auto& c) -> auto& { return c.oekf.fadeVelocityOnly; });
  flag(
      "oekf.trustOnDivergence", tr("Trust the measurement on divergence"),
      tr("On divergence use the unclipped innovation (all weights 1)."),
      [](auto& c) -> auto& { return c.oekf.trustOnDivergence; });
  section(tr("Slide test"));
  flag(
      "oekf.slideTest", tr("Slide test"),
      tr("A foot sliding in stance: innovations that point one way while the IMU sees the "
         "foot accelerate. The OEKF then rolls back and coasts on the INS."),
      [](auto& c) -> auto& { return c.oekf.slideTest; });
  real(
      "oekf.slideOnsetSeconds", tr("Test window"), tr("s"),
      tr("The innovations of this long a window are summed and tested together."),
      [](auto& c) -> auto& { return c.oekf.slideOnsetSeconds; }, 0.0, 10.0);
  real(
      "oekf.slideSigma", tr("Slide threshold"), tr("σ"),
      tr("The window's sum, in its standard deviations, that makes a slide."),
      [](auto& c) -> auto& { return c.oekf.slideSigma; }, 0.0, 1000.0);
  real(
      "oekf.slideMaxSeconds", tr("Longest coast"), tr("s"),
      tr("After coasting this long the zero-velocity updates resume."),
      [](auto& c) -> auto& { return c.oekf.slideMaxSeconds; }, 0.0, 100.0);
  real(
      "oekf.slideAcc", tr("Acceleration of a moving foot"), tr("m/s²"),
      tr("Horizontal acceleration above this shows the foot moving."),
      [](auto& c) -> auto& { return c.oekf.slideAcc; }, 0.0, 1000.0);
  real(
      "oekf.slideRefractorySeconds", tr("Slide refractory time"), tr("s"),
      tr("No second slide is called within this time of one (a slide is rare)."),
      [](auto& c) -> auto& { return c.oekf.slideRefractorySeconds; }, 0.0, 3600.0);
  page(tr("Magnetometer"));
  flag(
      "magAiding.enabled", tr("Heading aiding"),
      tr("Correct KF and OEKF heading from the magnetometer in stance (only with a "
         "magnetometer)."),
      [](auto& c) -> auto& { return c.magAiding.enabled; });
  real(
      "magAiding.sigmaDeg", tr("Heading noise"), tr("deg"),
      tr("Standard deviation of the magnetic heading measurement."),
      [](auto& c) -> auto& { return c.magAiding.sigmaDeg; }, 0.0, 180.0);
  real(
      "magAiding.fieldTolerance", tr("Field magnitude tolerance"), tr("× reference"),
      tr("Refuse readings whose |m| differs from the reference by more than this fraction."),
      [](auto& c) -> auto& { return c.magAiding.fieldTolerance; }, 0.0, 10.0);
  real(
      "magAiding.dipToleranceDeg", tr("Dip tolerance"), tr("deg"),
      tr("Refuse readings whose dip angle differs from the reference by more than this."),
      [](auto& c) -> auto& { return c.magAiding.dipToleranceDeg; }, 0.0, 180.0);
  real(
      "magAiding.innovationGateDeg", tr("Heading innovation gate"), tr("deg"),
      tr("Refuse heading corrections larger than this."),
      [](auto& c) -> auto& { return c.magAiding.innovationGateDeg; }, 0.0, 180.0);
  real(
      "magAiding.minStanceSeconds", tr("Stance before aiding"), tr("s"),
      tr("Aid only after the stance has lasted this long."),
      [](auto& c) -> auto& { return c.magAiding.minStanceSeconds; }, 0.0, 60.0);
  real(
      "magAiding.recoverySeconds", tr("Heading recovery after"), tr("s"),
      tr("When every heading for this long (and at least 10) was refused by the innovation gate, "
         "the filter's own heading is taken to be lost and the next one is taken (0: never)."),
      [](auto& c) -> auto& { return c.magAiding.recoverySeconds; }, 0.0, 3600.0);
  page(tr("Prefilter"));
  section(tr("Impulse rejection"));
  flag(
      "impulse.enabled", tr("Reject impulses"),
      tr("A single sample between two still ones that stands off their mean is a glitch; "
         "it is replaced by that mean."),
      [](auto& c) -> auto& { return c.impulse.enabled; });
  real(
      "impulse.stillAcc", tr("Still: | |a| − g | below"), tr("m/s²"),
      tr("A neighbour is still when its specific force is this close to g."),
      [](auto& c) -> auto& { return c.impulse.stillAcc; }, 0.0, 1000.0);
  real(
      "impulse.stillGyro", tr("Still: |ω| below"), tr("rad/s"),
      tr("And its angular rate below this."), [](auto& c) -> auto& { return c.impulse.stillGyro; },
      0.0, 1000.0);
  real(
      "impulse.acc", tr("Accelerometer impulse above"), tr("m/s²"),
      tr("A sample this far from its neighbours' mean is an impulse."),
      [](auto& c) -> auto& { return c.impulse.acc; }, 0.0, 1000.0);
  real(
      "impulse.gyro", tr("Gyroscope impulse above"), tr("rad/s"),
      tr("Or with an angular rate this far from theirs."),
      [](auto& c) -> auto& { return c.impulse.gyro; }, 0.0, 1000.0);
  section(tr("Wavelet denoising"));
  flag(
      "prefilter.enabled", tr("Wavelet denoising"),
      tr("Denoise accelerometer and gyroscope before the pipeline (off by default)."),
      [](auto& c) -> auto& { return c.prefilter.enabled; });
  std::vector<ParamChoice> wavelets;
  for (const std::string& name : analysis::waveletNames()) wavelets.push_back({name, nullptr});
  choice(
      "prefilter.wavelet", tr("Wavelet"), tr("Daubechies or symlet filter of the transform."),
      [](auto& c) -> auto& { return c.prefilter.wavelet; }, wavelets);
  integer(
      "prefilter.level", tr("Decomposition level J"), tr("levels"),
      tr("Number of wavelet levels; 3 or fewer for walking data."),
      [](auto& c) -> auto& { return c.prefilter.level; }, 1, 12);
  choice("prefilter.threshold", tr("Threshold rule"),
         tr("How the detail-coefficient threshold is chosen."),
         [](auto& c) -> auto& { return c.prefilter.threshold; },
         {{"rigrsure", tr("rigrsure (Stein's unbiased risk)")},
          {"heursure", tr("heursure (heuristic SURE)")},
          {"sqtwolog", tr("sqtwolog (universal)")},
          {"minimaxi", tr("minimaxi (minimax)")}});
  flag(
      "prefilter.soft", tr("Soft thresholding"),
      tr("Shrink coefficients towards zero (soft) instead of cutting them (hard)."),
      [](auto& c) -> auto& { return c.prefilter.soft; });
  choice("prefilter.scaling", tr("Noise scaling"),
         tr("How the threshold is scaled by the noise level."),
         [](auto& c) -> auto& { return c.prefilter.scaling; },
         {{"one", tr("one (no scaling)")},
          {"sln", tr("sln (first-level noise)")},
          {"mln", tr("mln (level-dependent noise)")}});
  real(
      "prefilter.blockSeconds", tr("Live block length"), tr("s"),
      tr("Sliding block of the live variant; sets its delay."),
      [](auto& c) -> auto& { return c.prefilter.blockSeconds; }, 0.01, 600.0);

  const PipelineConfig defaults;
  for (Param& p : m_rows) p.defaultValue = p.get(defaults);
  return std::move(m_rows);
}

#undef FOOTNAV_TR_CONTEXT

std::string formatNumber(double v) {
  // The fewest significant digits (at least 6, so 30000 is not 3e+04) that
  // read back to the same double; to_chars ignores the C locale.
  std::array<char, 64> buf{};
  for (int precision = 1; precision <= 17; ++precision) {
    const auto out = std::to_chars(buf.data(), buf.data() + buf.size(), v,
                                   std::chars_format::general, std::max(precision, 6));
    double back = 0.0;
    std::from_chars(buf.data(), out.ptr, back);
    if (back == v || precision == 17 || !std::isfinite(v)) return {buf.data(), out.ptr};
  }
  return {};
}

}  // namespace

const std::vector<Param>& paramTable() {
  static const std::vector<Param> table = ParamRows().build();
  return table;
}

const Param* findParam(std::string_view key) {
  const auto& t = paramTable();
  const auto it = std::find_if(t.begin(), t.end(), [key](const Param& p) { return p.key == key; });
  return it == t.end() ? nullptr : &*it;
}

std::string formatParamValue(const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return formatNumber(*d);
  if (const auto* i = std::get_if<int>(&v)) return std::to_string(*i);
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  return std::get<std::string>(v);
}

std::string Param::rangeText() const {
  switch (kind) {
    case ParamKind::Real:
    case ParamKind::Integer:
      return std::isinf(max) ? ">= " + formatNumber(min)
                             : formatNumber(min) + ".." + formatNumber(max);
    case ParamKind::Flag:
      return "true|false";
    case ParamKind::Choice: {
      std::string out;
      for (const ParamChoice& c : choices) out += (out.empty() ? "" : "|") + c.value;
      return out;
    }
  }
  return {};
}

std::string Param::check(const ParamValue& v) const {
  const std::string shown = key + " = " + formatParamValue(v);
  const std::string withUnit = *unit ? std::string(" ") + unit : std::string();
  switch (kind) {
    case ParamKind::Real:
    case ParamKind::Integer: {
      double x = 0.0;
      if (kind == ParamKind::Real && std::holds_alternative<double>(v)) {
        x = std::get<double>(v);
        if (!std::isfinite(x)) return shown + " is not a finite number";
      } else if (kind == ParamKind::Integer && std::holds_alternative<int>(v)) {
        x = std::get<int>(v);
      } else {
        return shown + (kind == ParamKind::Real ? " is not a number" : " is not a whole number") +
               " (allowed " + rangeText() + withUnit + ")";
      }
      if (x >= min && x <= max) return {};
      if (std::isinf(max)) return shown + " is below " + formatNumber(min) + withUnit;
      return shown + " is outside " + rangeText() + withUnit;
    }
    case ParamKind::Flag:
      return std::holds_alternative<bool>(v) ? std::string() : shown + " is not true or false";
    case ParamKind::Choice: {
      const auto* s = std::get_if<std::string>(&v);
      if (s && std::any_of(choices.begin(), choices.end(),
                           [s](const ParamChoice& c) { return c.value == *s; }))
        return {};
      std::string allowed;
      for (const ParamChoice& c : choices) allowed += (allowed.empty() ? "" : ", ") + c.value;
      return shown + " is not one of " + allowed;
    }
  }
  return {};
}

}  // namespace footnav
