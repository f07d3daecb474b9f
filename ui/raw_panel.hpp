// Dock 1, raw sensors: accelerometer, gyroscope and magnetometer x/y/z over a
// rolling window (5/10/30/60 s) live, the whole walk on replay.
#pragma once

#include "ui/derived_series.hpp"
#include "ui/panel.hpp"

#include <QCheckBox>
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
  /// The denoised overlay (Figures 10-11): the prefilter's settings, computed off the GUI thread.
  void setDenoisedShown(bool on);
  [[nodiscard]] const DerivedSeries& denoised() const { return *m_denoised; }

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
  QCheckBox* m_denoiseBox;
  DerivedSeries* m_denoised;
  std::array<std::vector<int>, 2> m_denoisedLines;  ///< acc, gyro charts' overlay lines
};

}  // namespace footnav::ui
