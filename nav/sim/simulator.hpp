// Walk simulator: a foot trajectory along a route with stance and swing
// phases, and what a 9-axis IMU strapped to that foot reads, with the sensor
// errors of the seed paper's Tables 1-3 and optional faults. Ground truth
// comes with it. Deterministic for a given config and seed (same bytes on
// every platform: own normal generator on std::mt19937_64).
//
// Frames (algorithms.md 1.1, log-format.md): nav frame ENU, body x toward the
// toes, y left, z up. Attitude q = q_nb (Hamilton, body to nav, 1.2); the ideal
// IMU reads f_b = R(q)^T (a_n - g_n), g_n = [0, 0, -g], and w_b with
// q' = 0.5 q (x) [0, w_b]. Position, velocity, acceleration, attitude and rate
// are analytic (polynomial profiles), so they are mutually exact.
#pragma once

#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace footnav::sim {

/// Sensor error model. Densities are one-sided white-noise densities; the
/// white noise of one sample has std = density * sqrt(rate). Defaults are the
/// seed paper's (= paper()): Table 1 ranges and densities, Tables 2-3 in SI,
/// averaged over the axes unless noted.
struct NoiseModel {
  /// m/s^2/sqrt(Hz): VRW 0.0404/0.0446/0.0435 m/s/sqrt(h) (Table 2), mean / 60.
  double accNoiseDensity = 7.1e-4;
  /// rad/s/sqrt(Hz): ARW 0.432/0.465/0.435 deg/sqrt(h) (Table 3), mean / 60 in rad.
  double gyrNoiseDensity = 1.29e-4;
  /// m/s^2: bias instability 4.38/0.73/1.09 m/s/h (Table 2); median axis 1.09 / 3600
  /// (the mean is dominated by the suspect x axis, algorithms.md 9.1 [I-12]).
  double accBiasInstability = 3.0e-4;
  /// rad/s: bias instability 16.3/10.9/13.7 deg/h (Table 3), mean 13.6 deg/h.
  double gyrBiasInstability = 6.6e-5;
  /// s: correlation time of the first-order Gauss-Markov bias instability
  /// (stationary std = the bias instability above). Not in the paper.
  double biasCorrelationTime = 100.0;
  /// m/s^2/sqrt(s): acceleration random walk 7.86/6.57 m/s/h^1.5 (Table 2, y and z)
  /// / 3600^1.5; the x value 81 is 10x the others and suspect ([I-12]).
  double accRandomWalk = 3.3e-5;
  /// rad/s/sqrt(s): rate random walk; Table 3 has none, typical MEMS value (25 deg/h^1.5).
  double gyrRandomWalk = 2e-6;
  double accTurnOnBias = 0.02;   ///< m/s^2 std of the constant bias drawn per axis (not in paper)
  double gyrTurnOnBias = 0.002;  ///< rad/s std of the constant bias drawn per axis (not in paper)
  /// m/s^2 LSB, 0 = none. A 16-bit converter over +-50 m/s^2 (Table 1): 100/65536.
  /// The paper's accelerometer "quantization" values (0.035-0.041 m/s, Table 2) are
  /// inconsistent with its VRW and unusable (algorithms.md 9.1 [I-12]).
  double accQuantum = 100.0 / 65536.0;
  /// rad/s LSB, 0 = none. 16-bit over +-450 deg/s; its angle quantization
  /// LSB * dt / sqrt(12) = 0.7 urad at 100 Hz, the order of Table 3's 1.2-1.5 urad.
  double gyrQuantum = 900.0 / 65536.0 * kDegToRad;
  double accRange = 50.0;               ///< m/s^2, saturation (Table 1: +-50 m/s^2)
  double gyrRange = 450.0 * kDegToRad;  ///< rad/s, saturation (Table 1: +-450 deg/s)
  double magRange = 80.0;               ///< uT, saturation (Table 1: +-80 uT)
  /// uT per sample std: Table 1's 200 uG/sqrt(Hz) = 0.02 uT/sqrt(Hz) at 100 Hz.
  double magNoise = 0.2;
  /// Per-axis scale-factor error, std of the fraction drawn per axis per walk
  /// (0.01 = 1 %): reading = (1 + s_i) * true. 0 in the paper model.
  double accScaleFactor = 0.0;
  double gyrScaleFactor = 0.0;  ///< the same for the gyro
  /// rad, std of each of the six off-diagonal terms of the sensor's axis
  /// misalignment (non-orthogonality plus mounting of the die), drawn per walk.
  double accMisalignment = 0.0;
  double gyrMisalignment = 0.0;  ///< the same for the gyro
  /// rad/s per m/s^2: std of each element of the gyro's g-sensitivity matrix
  /// (the gyro reads G * specific force on top of the rate), drawn per walk.
  double gyrGSensitivity = 0.0;
  bool enabled = true;  ///< false = ideal sensors ("ideal"): no noise, bias, quantum or range

  [[nodiscard]] static NoiseModel paper();
  [[nodiscard]] static NoiseModel ideal();
  /// A consumer 6-axis MEMS part at its datasheet's typical figures
  /// (BMI160 / ICM-20948 / LSM6DSx class, docs/simulator.md): +-16 g, +-2000 deg/s.
  [[nodiscard]] static NoiseModel consumer();
  /// An industrial factory-calibrated IMU (ADIS1647x / ADIS1650x class).
  [[nodiscard]] static NoiseModel industrial();
  /// "paper", "ideal", "consumer", "industrial"; throws std::invalid_argument
  /// listing the names on an unknown one.
  [[nodiscard]] static NoiseModel preset(const std::string& name);
  [[nodiscard]] static std::vector<std::string> presetNames();
  /// The preset this model equals, or "custom".
  [[nodiscard]] std::string name() const;
  [[nodiscard]] bool operator==(const NoiseModel&) const = default;
};

/// Injected faults (all off by default). Counts are per walk; a count larger
/// than the walk allows is clamped, and SimResult::faults tells what was done.
struct FaultConfig {
  /// Single-sample accel+gyro spikes at random samples of the stances between
  /// the first and the last stride (never in the still periods at either end).
  int spikes = 0;
  double spikeAcc = 30.0;  ///< m/s^2 amplitude of a spike (random direction)
  double spikeGyr = 3.0;   ///< rad/s amplitude of a spike (random direction)
  int slips = 0;           ///< stances in which the foot truly slides (truth includes it)
  /// m/s cap on the peak slide speed. The slide's peak acceleration is also held
  /// below 0.45 m/s^2 so a zero-velocity detector still sees stance; with the
  /// default gait that limit sets the slide to about 4 cm.
  double slipSpeed = 0.3;
  /// Stances in which the foot skids just after heel strike: a quick slide of
  /// about skidDistance along the walking direction over 0.2 s (peak speed
  /// ~0.3 m/s, peak acceleration ~4 m/s^2), fast for a ZUPT yet gentle enough
  /// that the detector still declares stance: the wrong zero-velocity
  /// measurement the OEKF's outlier weight exists for (algorithms.md 8.1).
  int skids = 0;
  double skidDistance = 0.03;  ///< m
  int lostSamples = 0;         ///< samples removed from the log (runs of 1-5; seq shows the gaps)
  /// Timestamp jitter std, microseconds, in the log's t only (clipped at 0.45
  /// sample periods so t keeps increasing).
  double jitterUs = 0.0;
  int magDisturbances = 0;         ///< 2-5 s segments where a local field adds to the magnetometer
  double magDisturbanceUt = 30.0;  ///< uT, magnitude of that local field (random direction)

  /// Samples per spike: each spike lasts 1..spikeSamples consecutive samples
  /// (drawn per spike, one random direction, amplitude drawn per sample). 1 = today's.
  int spikeSamples = 1;
  /// Spikes anywhere between the first and the last stride (swing and stance),
  /// not only in stances.
  bool spikeAnywhere = false;
  /// m/s^2: when > 0, each spike's amplitude is drawn uniformly in
  /// [spikeAccMin, spikeAcc] instead of being spikeAcc.
  double spikeAccMin = 0.0;
  double spikeGyrMin = 0.0;  ///< rad/s, the same for the gyro part
  /// m, > 0: slips slide a distance drawn in [slipDistance / 3, slipDistance]
  /// over the middle 80 % of the stance (the slipSpeed and acceleration caps off).
  double slipDistance = 0.0;
  /// g, > 0: the accelerometer saturates at +-clipAccG (below its range): a
  /// sensor configured for a smaller range than the gait needs.
  double clipAccG = 0.0;
  double clipGyrDps = 0.0;  ///< deg/s, the same for the gyro
  /// Data gaps between the first and the last stride, 2 s apart at least:
  /// the log loses gapMinSeconds..gapSeconds of rows (Drop), has them as NaN
  /// rows (Nan), or its clock jumps forward by that much with no row missing
  /// (Jump). The truth keeps every true sample (Drop, Nan) or follows the
  /// log's clock (Jump), so a track can be scored across the gap.
  int gaps = 0;
  double gapSeconds = 3.0;     ///< s, longest gap
  double gapMinSeconds = 1.0;  ///< s, shortest gap
  enum class GapKind { Drop, Nan, Jump, Mixed };
  GapKind gapKind = GapKind::Drop;  ///< Mixed: each gap's kind drawn

  /// Parses "spikes=5,slips=3,lost=10,jitter=200,mag=2" (cli --outliers / --faults);
  /// also spike_acc, spike_gyr, slip_speed, mag_ut, spike_len, spike_any,
  /// spike_acc_min, spike_gyr_min, slip_m, clip_g, clip_dps, gaps, gap_s,
  /// gap_min_s, gap_kind (drop|nan|jump|mixed). Empty = no faults.
  /// Throws std::invalid_argument naming the item and what is wrong.
  [[nodiscard]] static FaultConfig parse(const std::string& spec);
  /// The spec parse() reads back ("none" when nothing is injected).
  [[nodiscard]] std::string toString() const;
  [[nodiscard]] bool any() const;
  [[nodiscard]] bool operator==(const FaultConfig&) const = default;
};

/// Gait and route options. Defaults: a slow indoor pace. The paper route
/// (10.6 m) is 3+5+4 = 12 strides, 13 stance intervals, about 21 s with the
/// default still periods (cli.md's example walk: 13 intervals, 24 s).
struct GaitConfig {
  double strideLength = 0.88;    ///< m per stride (one foot's footfall to its next)
  double strideTime = 1.5;       ///< s per stride cycle when walking (stance + swing)
  double stanceFraction = 0.65;  ///< share of the cycle with the foot flat
  bool running = false;          ///< run the middle third of the route (by distance)
  double runStrideLength = 1.5;  ///< m, running stride
  double runStrideTime = 0.9;    ///< s, running cycle
  double runStanceFraction = 0.35;
  /// s, > 0: at each corner the foot turns in place (lift 3 cm, pivot, set down)
  /// instead of turning during the swings; keep >= 0.8 s for 135 deg turns so the
  /// yaw rate stays under the gyro range.
  double turnInPlaceSeconds = 0.0;
  double swingHeight = 0.10;      ///< m, peak lift of the IMU in a walking swing
  double heelOffPitchDeg = 35.0;  ///< peak toe-down pitch after heel-off (toe-up at strike ~1/3)
  double swingRollDeg = 4.0;      ///< peak roll (eversion) during a swing
  double mountRollDeg = 0.0;      ///< IMU mounting tilt on the foot (constant)
  double mountPitchDeg = 0.0;

  // Realism (docs/simulator.md). Every default is off: today's idealised foot.
  /// Heel-to-toe roll: share of each ground contact (stanceFraction of the
  /// cycle) spent rolling from heel strike to foot flat, and from heel rise to
  /// toe-off. The foot is flat for the rest (SimResult::stanceIntervals).
  double loadingFraction = 0.0;
  double heelRiseFraction = 0.0;
  double strikePitchDeg = 20.0;  ///< toe-up pitch at heel strike (with loadingFraction > 0)
  double toeOffPitchDeg = 45.0;  ///< toe-down pitch at toe-off (with heelRiseFraction > 0)
  double heelLeverM = 0.10;      ///< m, IMU ahead of the heel's contact point (roll pivot)
  double toeLeverM = 0.08;       ///< m, IMU behind the toe's (metatarsal) pivot
  double imuHeightM = 0.06;      ///< m, IMU above the sole
  /// Micro-motion of a foot that stands: rms of a smooth 2-12 Hz wobble per
  /// axis, position (mm) and attitude (deg), under a flat-top envelope over
  /// every stance (the still periods too). Part of the truth.
  double stanceJitterMm = 0.0;
  double stanceJitterDeg = 0.0;
  /// Heel-strike shock: a damped oscillation of the sensor at every heel
  /// strike, peak shockG (g, each strike 0.5-1 x), at shockHz with decay time
  /// shockDecayMs, mostly along the body's z and -x; net velocity change zero.
  /// The sensor's own ringing (mount, housing): the truth does not carry its
  /// few-mm displacement. Seen through the sensor's anti-alias filter (cut-off
  /// 0.4 x the rate): attenuated above it, moved below 0.3 x the rate.
  double shockG = 0.0;
  double shockHz = 35.0;
  double shockDecayMs = 10.0;
  double shockRateDps = 0.0;  ///< deg/s, peak gyro ringing of the same shock
  /// m up per stride (stairs: two steps of 0.17 m = 0.34; negative = down).
  double climbPerStride = 0.0;
  /// Roll fractions of a running stride (see loadingFraction).
  double runLoadingFraction = 0.0;
  double runHeelRiseFraction = 0.0;

  /// A realistic walk at `speed` m/s (0.3-2.5): stride time 0.72 + 0.37 / v s
  /// (1.0-1.2 s at 1.0-1.4 m/s), stride length v * T, contact 0.70 - 0.06 v of
  /// the cycle with heel-to-toe roll (foot flat from ~8 % of the cycle to heel
  /// rise), stance micro-motion and a heel-strike shock growing with speed.
  [[nodiscard]] static GaitConfig forSpeed(double speed);
  /// "paper" (= GaitConfig{}, idealised), "slow" (0.6 m/s), "normal" (1.3),
  /// "fast" (1.9), "run" (normal walk, the middle third run at ~3 m/s),
  /// "stairs-up", "stairs-down" (0.34 m per stride, 0.6 m strides).
  [[nodiscard]] static GaitConfig preset(const std::string& name);
  [[nodiscard]] static std::vector<std::string> presetNames();
  [[nodiscard]] bool operator==(const GaitConfig&) const = default;
};

struct SimConfig {
  /// Named route ("paper", "square", "corridor"). With `waypoints`, only the
  /// name the log's `route` metadata gets ("custom" if it is a named route's).
  std::string route = "paper";
  std::vector<Checkpoint> waypoints;  ///< when non-empty, walked instead of the named route
  int laps = 1;  ///< walk the route this many times (open routes: back and forth)
  double rateHz = 100.0;
  std::uint64_t seed = 1;
  double stillSeconds = 2.0;  ///< standing still at start and end
  NoiseModel noise = NoiseModel::paper();
  FaultConfig faults;
  GaitConfig gait;
  bool magnetometer = true;
  double magneticFieldUt = 50.0;  ///< total field
  double magneticDipDeg = 60.0;   ///< inclination (positive down, northern hemisphere)
  bool fullTruth = true;          ///< fill SimResult::states (about 160 bytes a sample)
};

/// The complete true state at one sample instant, with what an ideal IMU reads.
struct TruthState {
  double t = 0.0;
  Vec3 p = Vec3::Zero();      ///< ENU position of the IMU, m
  Vec3 v = Vec3::Zero();      ///< m/s
  Vec3 a = Vec3::Zero();      ///< m/s^2 (kinematic, without gravity)
  Quat q = Quat::Identity();  ///< q_nb
  Vec3 gyr = Vec3::Zero();    ///< ideal angular rate w_b, rad/s
  Vec3 acc = Vec3::Zero();    ///< ideal specific force f_b, m/s^2
};

/// What the injected faults did (times on the true time base).
struct FaultRecord {
  struct Slip {
    double t0 = 0.0;
    double t1 = 0.0;
    Vec3 displacement = Vec3::Zero();  ///< m, ENU, horizontal
  };
  struct LostRun {
    std::uint64_t firstSeq = 0;  ///< seq of the first missing sample
    int count = 0;
  };
  std::vector<double> spikeTimes;  ///< t of each spiked sample
  std::vector<Slip> slips;
  std::vector<LostRun> lostRuns;
  std::vector<std::pair<double, double>> magDisturbances;  ///< [t0, t1]
  int lostSamples = 0;                                     ///< total removed
  struct Gap {
    double t0 = 0.0;  ///< true time of the first affected sample
    double seconds = 0.0;
    FaultConfig::GapKind kind = FaultConfig::GapKind::Drop;
    std::uint64_t firstSeq = 0;
    std::size_t samples = 0;  ///< rows missing (Drop) or NaN (Nan); 0 for Jump
  };
  std::vector<Gap> gaps;
  std::vector<double> shockTimes;  ///< heel strikes that rang (true t)
};

/// What `simulate` made. Truth (and states) are per log sample, at the true
/// sample time (equal to the log's t unless timestamp jitter was injected),
/// except with gaps (FaultConfig::gaps): the truth and states keep the
/// samples a Drop gap removed, and follow the log's clock after a Jump.
struct SimResult {
  io::WalkLog log;
  std::vector<TruthPoint> truth;
  std::vector<TruthState> states;  ///< empty unless SimConfig::fullTruth
  /// true [t0, t1] the foot stood flat on the ground (a slip slides inside one)
  std::vector<std::pair<double, double>> stanceIntervals;
  /// true [t0, t1] of each ground contact, heel strike to toe-off (equal to
  /// stanceIntervals without heel-to-toe roll)
  std::vector<std::pair<double, double>> contactIntervals;
  std::vector<Checkpoint> route;  ///< the waypoints walked
  FaultRecord faults;
};

/// Named routes' waypoints; "paper" is the seed paper's route (section 3.2):
/// (0,2.5) start, (-2.9,3.5), (1.04,5.55), (0.1,2.6) end; "square" a 10 m x 10 m
/// loop from the origin; "corridor" 30 m east and back. Throws
/// std::invalid_argument listing the names on an unknown name.
[[nodiscard]] std::vector<Checkpoint> namedRoute(const std::string& name);
[[nodiscard]] std::vector<std::string> routeNames();

/// Throws std::invalid_argument on a bad config (names the field).
[[nodiscard]] SimResult simulate(const SimConfig& cfg);

}  // namespace footnav::sim
