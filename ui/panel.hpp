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

inline double sampleTime(const app::SampleRec& s) { return s.t; }
inline double epochTime(const app::EpochRec& e) { return e.t; }
inline double errorTime(const app::ErrorRec& e) { return e.t; }

/// Filler over the walk's samples.
template <typename Value>
[[nodiscard]] TimeChart::Filler sampleFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->walk) return;
    decimateMinMax(st->walk->samples, st->samples, t0, t1, cols, sampleTime, value, out);
  };
}

/// Filler over the run's epochs.
template <typename Value>
[[nodiscard]] TimeChart::Filler epochFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->run) return;
    decimateMinMax(st->run->epochs, st->epochs, t0, t1, cols, epochTime, value, out);
  };
}

/// Filler over the run's errors against the reference.
template <typename Value>
[[nodiscard]] TimeChart::Filler errorFiller(const ViewState* st, Value value) {
  return [st, value](double t0, double t1, int cols, QList<QPointF>& out) {
    if (!st->run) return;
    decimateMinMax(st->run->errors, st->errors, t0, t1, cols, errorTime, value, out);
  };
}

/// Stance bands over [t0, t1] from the closed stance intervals plus the open one.
void stanceBands(const ViewState& st, double t0, double t1, std::vector<TimeChart::Band>& out);

}  // namespace footnav::ui
