// Attitude indicator for the cursor instant: an artificial horizon (roll and
// pitch) beside a heading dial (compass heading = 90 deg - ENU yaw).
#pragma once

#include <QWidget>

namespace footnav::ui {

class AttitudeIndicator : public QWidget {
  Q_OBJECT
 public:
  explicit AttitudeIndicator(QWidget* parent = nullptr);
  /// Degrees; yaw about z, 0 along east, counter-clockwise positive (log-format.md).
  void setAttitude(double rollDeg, double pitchDeg, double yawDeg, bool valid);
  [[nodiscard]] QSize sizeHint() const override { return {260, 130}; }
  [[nodiscard]] QSize minimumSizeHint() const override { return {180, 90}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  void paintHorizon(QPainter& p, const QRectF& r) const;
  void paintHeading(QPainter& p, const QRectF& r) const;

  double m_roll = 0.0, m_pitch = 0.0, m_yaw = 0.0;
  bool m_valid = false;
};

}  // namespace footnav::ui
