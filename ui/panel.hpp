// What every dock panel shares: the frame's view of the walk (one snapshot of
// the store counts per refresh, so every line of a frame sees the same data),
// and the decimating fillers that read the Walk's chunked stores directly.
#pragma once

#include "app/walk.hpp"
#include "ui/decimate.hpp"
#include "ui/time_chart.hpp"

#include <QWidget>

#include <memory>

namespace footnav::ui {

/// One refresh's view (filled by the main window at ~30 Hz).
struct ViewState {
  std::shared_ptr<app::Walk> walk;
  std::shared_ptr<app::Run> run;
  std::size_t samples = 0;  ///< counts read once per frame (acquire)
  std::size_t epochs = 0;
  std::size_t errors = 0;
  std::size_t stances = 0;
  double t0 = 0.0;  ///< time range of the time plots
  double t1 = 1.0;
  double cursor = 0.0;  ///< the shared time cursor
  double head = 0.0;    ///< newest time shown (live: newest sample; replay: playhead)
  bool live = false;

  /// Index of the last epoch at or before t (0 when none).
  [[nodiscard]] std::size_t epochAt(double t) const {
    if (!run || epochs == 0) return 0;
    const std::size_t i =
        run->epochs.lowerBound(epochs, t, [](const app::EpochRec& e) { return e.t; });
    if (i < epochs && run->epochs[i].t <= t) return i;
    return i == 0 ? 0 : i - 1;
  }
};

/// Key that tells a panel whether its data or range changed since it drew.
struct RefreshKey {
  const void* walk = nullptr;
  const void* run = nullptr;
  std::size_t samples = 0, epochs = 0;
  double t0 = 0, t1 = 0;
  int width = 0;
  bool operator==(const RefreshKey&) const = default;
};

[[nodiscard]] inline RefreshKey refreshKey(const ViewState& s, int width) {
  return {s.walk.get(), s.run.get(), s.samples, s.epochs, s.t0, s.t1, width};
}

class Panel : public QWidget {
  Q_OBJECT
 public:
  using QWidget::QWidget;
  /// Called by the window's ~30 Hz timer; redraws only what changed.
  virtual void refresh(const ViewState& state) = 0;
  /// Moves the cursor marks (cheap).
  virtual void setCursorTime(double t) = 0;

 signals:
  void cursorRequested(double t);
};

// Function objects, not functions: passed to the decimation templates, a
// function pointer is an indirect call for every sample.
inline constexpr auto sampleTime = [](const app::SampleRec& s) { return s.t; };
inline constexpr auto epochTime = [](const app::EpochRec& e) { return e.t; };
inline constexpr auto errorTime = [](const app::ErrorRec& e) { return e.t; };

/// Filler over the walk's samples.
template <typename Value>
[[nodiscard]] TimeChart::Filler sampleFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->walk) return;
    decimateMinMaxN<1>(
        st->walk->samples, st->samples, t0, t1, cols, sampleTime,
        [&value](const app::SampleRec& s) { return std::array<double, 1>{value(s)}; }, {&out});
  };
}

/// Filler over the run's epochs.
template <typename Value>
[[nodiscard]] TimeChart::Filler epochFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->run) return;
    decimateMinMaxN<1>(st->run->epochs, st->epochs, t0, t1, cols, epochTime,
                       [&value](const app::EpochRec& e) { return std::array<double, 1>{value(e)}; },
                       {&out});
  };
}

/// Filler over the run's errors against the reference.
template <typename Value>
[[nodiscard]] TimeChart::Filler errorFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->run) return;
    decimateMinMaxN<1>(st->run->errors, st->errors, t0, t1, cols, errorTime,
                       [&value](const app::ErrorRec& r) { return std::array<double, 1>{value(r)}; },
                       {&out});
  };
}

/// One pass over a store for N lines: values(slot) -> std::array<double, N>.
template <std::size_t N, typename Store, typename TimeOf, typename Values>
void fillGroup(const Store& store, std::size_t n, double t0, double t1, int cols, TimeOf timeOf,
               Values values, QList<QPointF>* const* outs) {
  std::array<QList<QPointF>*, N> o;
  std::copy(outs, outs + N, o.begin());
  decimateMinMaxN<N>(store, n, t0, t1, cols, timeOf, values, o);
}

/// Group filler over the walk's samples (N lines in one pass).
template <std::size_t N, typename Values>
[[nodiscard]] TimeChart::GroupFiller sampleGroupFiller(const ViewState* st, Values values) {
  return [st, values](double t0, double t1, int cols, QList<QPointF>* const* outs) {
    if (!st->walk) return;
    fillGroup<N>(st->walk->samples, st->samples, t0, t1, cols, sampleTime, values, outs);
  };
}

/// Group filler over the run's epochs (N lines in one pass).
template <std::size_t N, typename Values>
[[nodiscard]] TimeChart::GroupFiller epochGroupFiller(const ViewState* st, Values values) {
  return [st, values](double t0, double t1, int cols, QList<QPointF>* const* outs) {
    if (!st->run) return;
    fillGroup<N>(st->run->epochs, st->epochs, t0, t1, cols, epochTime, values, outs);
  };
}

/// Group filler over the run's errors (N lines in one pass).
template <std::size_t N, typename Values>
[[nodiscard]] TimeChart::GroupFiller errorGroupFiller(const ViewState* st, Values values) {
  return [st, values](double t0, double t1, int cols, QList<QPointF>* const* outs) {
    if (!st->run) return;
    fillGroup<N>(st->run->errors, st->errors, t0, t1, cols, errorTime, values, outs);
  };
}

/// Stance bands over [t0, t1] from the closed stance intervals plus the open one.
void stanceBands(const ViewState& st, double t0, double t1, std::vector<TimeChart::Band>& out);

}  // namespace footnav::ui
