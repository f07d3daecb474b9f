// Series derived from a walk's samples for overlays (issue 17): the prefilter's
// denoised accelerometer and gyroscope (raw-sensors panel) and the raw attitude
// measurement, accelerometer tilt and magnetometer heading (attitude panel).
// Computed off the GUI thread (QtConcurrent) when switched on, again when the
// walk or its run changes or a live walk has grown by a fifth; the panels read
// the result like the walk's own stores.
#pragma once

#include "app/chunked_store.hpp"
#include "ui/panel.hpp"

#include <QFutureWatcher>
#include <QObject>

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace footnav::ui {

/// Two triads at a time: denoised (a = acc, b = gyro) or raw attitude (a = roll, pitch, yaw deg).
struct DerivedRec {
  double t = 0.0;
  std::array<float, 3> a{};
  std::array<float, 3> b{};
};
using DerivedStore = app::ChunkedStore<DerivedRec>;

class DerivedSeries : public QObject {
  Q_OBJECT
 public:
  /// Runs on a worker thread: the samples seen so far and the run's config in, records out.
  /// An error is returned as a sentence in `error` (the panel shows it).
  using Compute = std::function<void(const std::vector<ImuSample>& samples,
                                     const PipelineConfig& cfg, DerivedStore& out, QString& error)>;

  explicit DerivedSeries(Compute compute, QObject* parent = nullptr);
  ~DerivedSeries() override;

  void setEnabled(bool on);
  [[nodiscard]] bool enabled() const { return m_enabled; }
  /// Called at each refresh: starts a computation when one is due and none runs.
  void update(const ViewState& state);
  /// The latest finished result (null before the first).
  [[nodiscard]] const DerivedStore* store() const { return m_store.get(); }
  [[nodiscard]] std::size_t size() const { return m_store ? m_store->size() : 0; }
  [[nodiscard]] const QString& error() const { return m_error; }
  [[nodiscard]] bool running() const { return m_watcher.isRunning(); }

  /// The built-in computations.
  static void denoise(const std::vector<ImuSample>& samples, const PipelineConfig& cfg,
                      DerivedStore& out, QString& error);
  static void rawAttitude(const std::vector<ImuSample>& samples, const PipelineConfig& cfg,
                          DerivedStore& out, QString& error);

 signals:
  void ready();

 private:
  struct Result {
    std::shared_ptr<DerivedStore> store;
    QString error;
  };
  Compute m_compute;
  bool m_enabled = false;
  std::shared_ptr<DerivedStore> m_store;
  QString m_error;
  QFutureWatcher<Result> m_watcher;
  const void* m_walk = nullptr;  ///< what the result (or the running task) was made from
  const void* m_run = nullptr;
  std::size_t m_samples = 0;
};

}  // namespace footnav::ui
