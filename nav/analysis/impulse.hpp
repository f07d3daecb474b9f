// Impulse rejection: a single-sample sensor glitch between two still
// samples (a spike) is replaced by the mean of its neighbours before
// anything else sees it. A foot at rest cannot move for one sample and be at
// rest again, so such a sample is not motion; left in, it both breaks the
// stance the ZUPT detector sees (its window statistics jump) and leaves a
// velocity error that nothing corrects until the next stance.
#pragma once

#include "nav/config.hpp"
#include "nav/types.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace footnav::analysis {

/// One sample of delay: push() hands on the sample before the one pushed.
class ImpulseFilter {
 public:
  ImpulseFilter(const ImpulseConfig& cfg, double gravity) : m_cfg(cfg), m_gravity(gravity) {}

  /// Appends to `out` the sample that became final (at most one).
  void push(const ImuSample& s, std::vector<ImuSample>& out);
  /// End of stream: the sample still held.
  void finish(std::vector<ImuSample>& out);
  /// Samples replaced so far.
  [[nodiscard]] std::size_t replaced() const { return m_replaced; }

 private:
  [[nodiscard]] bool still(const ImuSample& s) const;

  ImpulseConfig m_cfg;
  double m_gravity;
  std::optional<ImuSample> m_prev;  ///< last sample handed on (k-1)
  std::optional<ImuSample> m_cur;   ///< held, not yet final (k)
  std::size_t m_replaced = 0;
};

}  // namespace footnav::analysis
