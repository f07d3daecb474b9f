// Judging a run against its reference: truth interpolated at epoch times and
// the Table 4 summary of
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

/// Errors of one epoch against the truth; nullopt outside the truth's span.
[[nodiscard]] std::optional<ErrorRec> errorAt(const EpochRec& e, TruthInterpolator& truth);

/// Table 4 summary of a run over what it holds now (any thread may call it
/// with a snapshot count; the worker does, at about 1 Hz and at the end).
[[nodiscard]] RunSummary summarize(const Walk& walk, const Run& run, bool aligned);

/// Length of a track (m, horizontal), for the final-error percentage.
[[nodiscard]] double truthLength(const std::vector<TruthPoint>& truth);

}  // namespace footnav::app
