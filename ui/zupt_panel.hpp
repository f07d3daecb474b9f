// Dock 3, ZUPT: |a| and |w| with the detector's thresholds drawn, each
// condition's track (C1, C2, C3 of algorithms.md 4.1, the raw decision and
// the final stance), stance shaded, the stance fraction, and a warning when
// the fraction stays near zero (module not on the foot, thresholds off).
#pragma once

#include "ui/panel.hpp"

#include <QComboBox>
#include <QLabel>
#include <QTabWidget>

#include <cstdint>
#include <memory>
#include <vector>

namespace footnav::ui {

/// Logic-analyser lanes of the detector's binary decisions, x-aligned with a chart.
class LaneStrip : public QWidget {
  Q_OBJECT
 public:
  explicit LaneStrip(QWidget* parent = nullptr);
  void setData(const ViewState* state, double t0, double t1, double plotLeft, double plotWidth);
  void setCursorTime(double t);
  [[nodiscard]] QSize sizeHint() const override { return {300, 5 * 13 + 4}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  /// The lanes' bits per pixel column, for the current data and span.
  const std::vector<std::uint8_t>& columnBits(int columns);

  const ViewState* m_state = nullptr;
  double m_t0 = 0, m_t1 = 1, m_left = 40, m_width = 200, m_cursor = 0;
  // Kept between paints: a cursor move repaints the strip, the bits stay.
  struct BitsKey {
    std::size_t epochs = 0;
    double t0 = 0, t1 = 0;
    int columns = 0;
    bool operator==(const BitsKey&) const = default;
  };
  BitsKey m_bitsKey;
  std::weak_ptr<const app::Run> m_bitsRun;  // weak: a later run never matches a freed one
  std::vector<std::uint8_t> m_bits;
};

class ZuptPanel : public Panel {
  Q_OBJECT
 public:
  explicit ZuptPanel(QWidget* parent = nullptr);
  void refresh(const ViewState& state) override;
  void setCursorTime(double t) override;
  /// Shows or hides the "near zero" warning (from the worker's status).
  void setStance(double fraction, bool warning);
  [[nodiscard]] bool warningShown() const { return !m_warning->isHidden(); }
  [[nodiscard]] TimeChart* accChart() const { return m_acc; }
  /// The "Velocity" tab (Figure 14): east, north, up and ground speed of one estimator.
  [[nodiscard]] TimeChart* velocityChart() const { return m_velocity; }
  void showVelocity(int estimator);

 private:
  void updateThresholds();

  ViewState m_state;
  RefreshKey m_key;
  TimeChart* m_acc;
  TimeChart* m_gyro;
  LaneStrip* m_lanes;
  QTabWidget* m_tabs;
  TimeChart* m_velocity;
  QComboBox* m_velocitySource;
  std::size_t m_velocityEst = 2;  ///< the combo's estimator, kept: read for every epoch
  QLabel* m_fraction;
  QLabel* m_warning;
  const void* m_thresholdRun = nullptr;
};

}  // namespace footnav::ui
