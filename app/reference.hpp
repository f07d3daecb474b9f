// Judging a run against its reference: truth interpolated at epoch times,
// the heading@1m alignment of cli.md ("process"), and the Table 4 summary of
// algorithms.md 11.1 (with CEP and final error of 11.2). Plain C++ on the
// Walk's records; the worker calls it, the GUI only reads the results.
#pragma once

#include "app/walk.hpp"

#include <optional>
#include <vector>

namespace footnav::app {

/// Linear interpolation of a truth trajectory sorted by time. Queries that
/// move forward are O(1) amortised (a cursor is kept).
class TruthInterpolator {
 public:
  explicit TruthInterpolator(const std::vector<TruthPoint>* truth, double period = 0.0)
      : m_truth(truth), m_period(period) {}
  /// ENU position at t; nullopt outside the truth's time span.
  [[nodiscard]] std::optional<Vec3> at(double t);

 private:
  const std::vector<TruthPoint>* m_truth;
  double m_period;
  std::size_t m_index = 0;  ///< eval::interpolate's hint
};

/// True when the walk needs the heading@1m alignment: a timed truth, and
/// neither a magnetometer nor a truth yaw fixes the starting heading.
[[nodiscard]] bool needsHeadingAlignment(const Walk& walk);

/// Holds epochs back until every estimator and the truth have moved 1 m from
/// the start, then rotates each estimator's track about its start so its first
/// metre points where the truth's does (cli.md "process"), and releases them.
class HeadingAligner {
 public:
  HeadingAligner(bool enabled, const std::vector<TruthPoint>* truth);
  /// Feeds one epoch; appends to `out` the epochs that are final.
  void push(const EpochRec& e, std::vector<EpochRec>& out);
  /// End of stream: releases what is held (rotated if the 1 m was reached).
  void finish(std::vector<EpochRec>& out);
  [[nodiscard]] bool applied() const { return m_ready && m_enabled; }

 private:
  void decide();
  void apply(EpochRec& e) const;

  bool m_enabled;
  const std::vector<TruthPoint>* m_truth;
  bool m_ready = false;
  std::vector<EpochRec> m_held;
  std::array<double, kEstimatorCount> m_delta{};
  EpochRec m_start{};
};

/// Errors of one epoch against the truth; nullopt outside the truth's span.
[[nodiscard]] std::optional<ErrorRec> errorAt(const EpochRec& e, TruthInterpolator& truth);

/// Table 4 summary of a run over what it holds now (any thread may call it
/// with a snapshot count; the worker does, at about 1 Hz and at the end).
[[nodiscard]] RunSummary summarize(const Walk& walk, const Run& run, bool aligned);

/// Length of a track (m, horizontal), for the final-error percentage.
[[nodiscard]] double truthLength(const std::vector<TruthPoint>& truth);

}  // namespace footnav::app
