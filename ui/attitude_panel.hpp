// Dock 2, attitude: roll, pitch and yaw over time of the fusion output or of
// an estimator (chosen), and the attitude indicator at the cursor instant.
#pragma once

#include "ui/attitude_indicator.hpp"
#include "ui/derived_series.hpp"
#include "ui/panel.hpp"

#include <QCheckBox>
#include <QComboBox>

namespace footnav::ui {

class AttitudePanel : public Panel {
  Q_OBJECT
 public:
  explicit AttitudePanel(QWidget* parent = nullptr);
  void refresh(const ViewState& state) override;
  void setCursorTime(double t) override;
  [[nodiscard]] AttitudeIndicator* indicator() const { return m_indicator; }
  [[nodiscard]] TimeChart* chart() const { return m_chart; }
  /// Raw attitude (accelerometer tilt, magnetometer heading) beside the chosen one (Figure 12).
  void setRawShown(bool on);
  [[nodiscard]] const DerivedSeries& raw() const { return *m_raw; }

 private:
  /// -1 = fusion, else the estimator index.
  [[nodiscard]] int source() const { return m_sourceIndex; }
  [[nodiscard]] const std::array<float, 3>& rpy(const app::EpochRec& e) const;

  ViewState m_state;
  RefreshKey m_key;
  QComboBox* m_source;
  int m_sourceIndex = 2;  ///< m_source's data, kept: rpy() is called for every epoch
  TimeChart* m_chart;
  AttitudeIndicator* m_indicator;
  QCheckBox* m_rawBox;
  DerivedSeries* m_raw;
  std::vector<int> m_rawLines;
};

}  // namespace footnav::ui
