// Noise terms read off an Allan deviation curve (algorithms.md 9.1; seed paper Tables 2
// and 3), their report units (cli.md `analyze`) and the filter's process noise (2.2).
#pragma once

#include "nav/analysis/allan.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace footnav::analysis {

enum class SensorKind { Accelerometer, Gyroscope, Magnetometer };

/// One fitted term, in SI (the axis's own unit, see NoiseTerms). Unresolved (nullopt)
/// when no part of the curve is dominated by it: the record is too short or too coarse.
struct FittedTerm {
  std::optional<double> value;
  double tauFrom = 0.0;    ///< s, first point of the region the line was fitted to
  double tauTo = 0.0;      ///< s, last point of that region
  std::size_t points = 0;  ///< curve points in the region
  [[nodiscard]] bool resolved() const { return value.has_value(); }
};

/// Coefficients of the IEEE 952 model sigma^2 = 3Q^2/tau^2 + N^2/tau + (2 ln2/pi) B^2 +
/// K^2 tau/3. Units for an axis measured in U (rad/s, m/s^2, uT):
/// Q in U*s, N in U*sqrt(s) (= U/sqrt(Hz)), B in U, K in U/sqrt(s).
struct NoiseTerms {
  FittedTerm quantization;     ///< Q: slope -1 line, read at tau = sqrt(3) s
  FittedTerm whiteNoise;       ///< N (ARW / VRW): slope -1/2 line at tau = 1 s
  FittedTerm biasInstability;  ///< B: slope 0 line / 0.6643
  FittedTerm randomWalk;       ///< K (RRW / AccRW): slope +1/2 line at tau = 3 s
};

struct NoiseFitOptions {
  int slopeWindow = 2;          ///< local log-log slope from +-slopeWindow neighbours
  double slopeTolerance = 0.2;  ///< a -1, -1/2, +1/2 term dominates where |slope - s| <=
  double flatTolerance = 0.2;   ///< the bias-instability floor: |slope| <= this
  std::size_t minPoints = 3;    ///< points a region needs where the term dominates
  double minShare = 0.5;        ///< "dominates": its share of sigma^2 at the point
  int refinements = 3;          ///< passes that remove the other terms' variance
};

/// Fixed-slope line fits in the regions where each term dominates (algorithms.md 9.1):
/// regions are searched in the order the terms appear along tau (Q, N, then K, then B
/// between N and K);
/// the candidate region of a term is the longest run of points whose local slope is
/// within the tolerance of the term's slope; the line (least squares in log-log, slope
/// fixed) is fitted there to the curve with the other fitted terms' variance removed,
/// using only points where the term keeps >= minShare of the variance, refined a few
/// times, and evaluated at the stated tau. Fewer than minPoints such points: unresolved
/// (e.g. the floor between a -1/2 and a +1/2 line is no bias instability).
[[nodiscard]] NoiseTerms fitNoiseTerms(const AllanCurve& curve, const NoiseFitOptions& opt = {});

/// The model's Allan deviation at tau from the resolved terms (for plots and checks).
[[nodiscard]] double modelAdev(const NoiseTerms& t, double tau);

/// The cli.md `analyze` keys of one axis in the seed paper's units, null where
/// unresolved. Accelerometer: velocity_random_walk_m_per_s_per_sqrt_h,
/// bias_instability_m_per_s_per_h, acceleration_random_walk_m_per_s_per_h_1_5,
/// quantization_m_per_s; gyroscope: angle_random_walk_deg_per_sqrt_h,
/// bias_instability_deg_per_h, rate_random_walk_deg_per_h_per_sqrt_h, quantization_urad;
/// magnetometer: white_noise_uT_per_sqrt_hz, bias_instability_uT.
[[nodiscard]] nlohmann::json reportTerms(SensorKind kind, const NoiseTerms& t);

/// One row of the report: key, value in report units (nullopt = unresolved), unit label.
struct ReportRow {
  std::string key;
  std::string label;
  std::string unit;
  std::optional<double> value;
};
[[nodiscard]] std::vector<ReportRow> reportRows(SensorKind kind, const NoiseTerms& t);

/// The filter's process noise from fitted terms (algorithms.md 2.2, 9.1):
/// {"kf":{"noise":{"accNoise": N_acc, "gyroNoise": N_gyro, "accBiasWalk": K_acc,
/// "gyroBiasWalk": K_gyro}}} in SI (m/s^2/sqrt(Hz), rad/s/sqrt(Hz), m/s^2/sqrt(s),
/// rad/s/sqrt(s)), the keys of nav/config.hpp's ProcessNoise. Each value is the RMS over
/// the triad's resolved axes (the isotropic density with the same trace of Q), times
/// `inflation`; a key is omitted when no axis of its triad resolved the term, so the
/// configuration's default stays. inflation = 1 gives the measured (datasheet-like)
/// values; the practical ZUPT tuning of 2.2 is 5-65x those (unmodelled scale-factor,
/// misalignment, vibration), so a walking filter wants roughly 10-60.
[[nodiscard]] nlohmann::json processNoiseJson(const std::array<NoiseTerms, 3>& acc,
                                              const std::array<NoiseTerms, 3>& gyro,
                                              double inflation = 1.0);

}  // namespace footnav::analysis
