#include "ui/panel.hpp"

namespace footnav::ui {

void stanceBands(const ViewState& st, double t0, double t1, std::vector<TimeChart::Band>& out) {
  out.clear();
  if (!st.run) return;
  const auto& stances = st.run->stances;
  const std::size_t n = st.stances;
  std::size_t i = stances.lowerBound(n, t0, [](const app::StanceRec& s) { return s.t1; });
  for (; i < n && stances[i].t0 <= t1; ++i) out.push_back({stances[i].t0, stances[i].t1});
  // The stance still open at the newest epoch (closed ones end before it).
  const std::size_t ne = st.epochs;
  if (ne == 0 || !st.run->epochs[ne - 1].has(app::kFlagStance)) return;
  const std::size_t lastClosed = n > 0 ? stances[n - 1].last : 0;
  std::size_t k = ne - 1;
  constexpr std::size_t kMaxScan = 20000;
  for (std::size_t steps = 0; k > lastClosed + 1 && steps < kMaxScan; ++steps) {
    if (!st.run->epochs[k - 1].has(app::kFlagStance)) break;
    --k;
  }
  if (n == 0 || k > lastClosed) out.push_back({st.run->epochs[k].t, st.run->epochs[ne - 1].t});
}

}  // namespace footnav::ui
