// Dock 1, raw sensors: accelerometer, gyroscope and magnetometer x/y/z over a
// rolling window (5/10/30/60 s) live, the whole walk on replay.
#pragma once

#include "ui/panel.hpp"

#include <QComboBox>
#include <QLabel>

#include <array>

namespace footnav::ui {

class RawPanel : public Panel {
  Q_OBJECT
 public:
  explicit RawPanel(QWidget* parent = nullptr);
  void refresh(const ViewState& state) override;
  void setCursorTime(double t) override;
  /// Rolling window of live plots, seconds.
  [[nodiscard]] double windowSeconds() const;
  [[nodiscard]] TimeChart* chart(int i) const { return m_charts.at(static_cast<std::size_t>(i)); }

 signals:
  void windowChanged(double seconds);

 private:
  [[nodiscard]] QString readoutText(double t, const std::array<double, 3>& acc,
                                    const std::array<double, 3>& gyr) const;
  ViewState m_state;
  RefreshKey m_key;
  std::array<TimeChart*, 3> m_charts{};
  QComboBox* m_window;
  QLabel* m_readout;
};

}  // namespace footnav::ui
