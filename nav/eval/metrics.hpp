// Evaluation metrics (algorithms.md 11): the seed paper's Table 4 (error
// range, RMSE, residual rate, confidence per axis) and the standard
// pedestrian-navigation measures (2D RMSE, final error and % of distance,
// CEP50/95). Errors are track minus truth interpolated at the track's times.
//
// Residual rate and confidence [I-15]: the seed paper does not define them;
// footnav uses the normalised RMSE and its complement,
//   r_a = 100 * sqrt(sum e_a^2) / sqrt(sum (p_a - mean p_a)^2),  c_a = 100 - r_a,
// the standard "fit percentage" pair that reproduces Table 4's c = 100 - r.
#pragma once

#include "nav/types.hpp"

#include <cstddef>
#include <vector>

namespace footnav::eval {

struct TrackPoint {
  double t = 0.0;
  Vec3 p = Vec3::Zero();
};

struct AxisError {
  double min = 0.0;              ///< m, signed
  double max = 0.0;              ///< m, signed
  double rmse = 0.0;             ///< m
  double residualRatePct = 0.0;  ///< NRMSE, %
  double confidencePct = 0.0;    ///< 100 - residual rate, %
};

struct TrackErrors {
  std::size_t n = 0;  ///< matched samples
  AxisError east;
  AxisError north;
  double rmse2d = 0.0;
  double max2d = 0.0;
  double mean2d = 0.0;
  double final = 0.0;             ///< |p_end - truth_end| horizontal, m
  double finalPctDistance = 0.0;  ///< final / distance travelled, %
  double cep50 = 0.0;
  double cep95 = 0.0;
  double distance = 0.0;  ///< m, reference path length used for the %
};

/// Truth linearly interpolated at t (clamped to its ends).
[[nodiscard]] Vec3 interpolate(const std::vector<TruthPoint>& truth, double t);
/// The same, for rising t: `hint` (start at 0) keeps where the last search
/// ended, so a whole track costs O(n) instead of O(n log n).
[[nodiscard]] Vec3 interpolate(const std::vector<TruthPoint>& truth, double t, std::size_t& hint);

/// Horizontal path length of a sequence of positions.
[[nodiscard]] double pathLength(const std::vector<TrackPoint>& track);
[[nodiscard]] double pathLength(const std::vector<TruthPoint>& truth);

/// Errors of a track against a timed truth; track samples outside the
/// truth's time span are not matched.
[[nodiscard]] TrackErrors errorsAgainstTruth(const std::vector<TrackPoint>& track,
                                             const std::vector<TruthPoint>& truth);

struct CheckpointErrors {
  double final = 0.0;             ///< |p_end - last checkpoint|, m
  double finalPctDistance = 0.0;  ///< of the estimated path length, %
  double distance = 0.0;          ///< estimated path length, m
  std::vector<double> nearest;    ///< each checkpoint's distance to the nearest track point, m
};

[[nodiscard]] CheckpointErrors errorsAgainstCheckpoints(const std::vector<TrackPoint>& track,
                                                        const std::vector<Checkpoint>& cps);

/// "heading@1m" (cli.md): the angle (rad, CCW) that turns the track's first
/// metre of travel onto the truth's first metre. 0 when either never moves 1 m.
[[nodiscard]] double headingAlignment(const std::vector<TrackPoint>& track,
                                      const std::vector<TruthPoint>& truth, double metres = 1.0);
/// The best rigid 2D fit of a track onto a timed truth (rotation about z and
/// horizontal translation, least squares over the matched samples: the
/// closed-form 2D Procrustes / Kabsch solution). Applied as
/// p' = R(angle) p + translation; z is left alone. Used to score walks whose
/// truth frame is unrelated to the track's (motion capture).
struct RigidFit {
  double angle = 0.0;  ///< rad, CCW
  Vec3 translation = Vec3::Zero();
};
[[nodiscard]] RigidFit rigidAlignment(const std::vector<TrackPoint>& track,
                                      const std::vector<TruthPoint>& truth);
void applyRigid(std::vector<TrackPoint>& track, const RigidFit& fit);

/// Rotates positions about `centre` by `angle` about z.
void rotateTrack(std::vector<TrackPoint>& track, const Vec3& centre, double angle);

}  // namespace footnav::eval
