// Colours and sizes shared by every panel, so INS, KF and OEKF look the same
// everywhere (floor plan, error curves, attitude, legends).
#pragma once

#include "nav/pipeline.hpp"

#include <QColor>
#include <QString>

#include <cmath>

namespace footnav::ui::theme {

[[nodiscard]] inline QColor estimatorColor(std::size_t i) {
  switch (i) {
    case 0:
      return QColor(0xE0, 0x6C, 0x1F);  // INS: orange
    case 1:
      return QColor(0x2F, 0x7E, 0xD8);  // KF: blue
    default:
      return QColor(0x1E, 0xA0, 0x5A);  // OEKF: green
  }
}
/// The map estimator (issue 14): magenta, apart from the three filters and the truth.
[[nodiscard]] inline QColor mapColor() { return QColor(0xC0, 0x1F, 0x8E); }
[[nodiscard]] inline QColor truthColor() { return QColor(0x50, 0x50, 0x58); }
[[nodiscard]] inline QColor fusionColor() { return QColor(0x8E, 0x44, 0xAD); }
[[nodiscard]] inline QColor cursorColor() { return QColor(0xD6, 0x28, 0x28); }
[[nodiscard]] inline QColor stanceColor() { return QColor(0x1E, 0xA0, 0x5A, 48); }
[[nodiscard]] inline QColor thresholdColor() { return QColor(0xC0, 0x39, 0x2B); }
/// x, y, z (and the same for roll, pitch, yaw).
[[nodiscard]] inline QColor axisColor(int axis) {
  switch (axis) {
    case 0:
      return QColor(0xD6, 0x27, 0x28);
    case 1:
      return QColor(0x2C, 0xA0, 0x2C);
    default:
      return QColor(0x1F, 0x77, 0xB4);
  }
}
/// "INS", "KF", "OEKF" (display names; the seed paper's Table 4 spelling).
[[nodiscard]] inline QString estimatorLabel(std::size_t i) {
  switch (i) {
    case 0:
      return QStringLiteral("INS");
    case 1:
      return QStringLiteral("KF");
    default:
      return QStringLiteral("OEKF");
  }
}

/// `v` with `decimals` decimals, without the sign of a value that rounds to
/// zero ("0.000", never "-0.000"); `width` as QString::arg's field width.
[[nodiscard]] inline QString fixed(double v, int decimals, int width = 0) {
  const double scale = std::pow(10.0, decimals);
  if (std::round(std::abs(v) * scale) == 0.0) v = 0.0;
  return QStringLiteral("%1").arg(v, width, 'f', decimals);
}

}  // namespace footnav::ui::theme
