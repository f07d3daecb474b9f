// Log-log Allan deviation plot with the fitted slope lines (algorithms.md 9.1),
// drawn with the figures' QPainter code (QtGui only: no widgets, no
// QApplication, any thread) and saved as PNG or SVG; used by `footnav-cli
// analyze --plot` (issue 13: the CLI no longer links Widgets for it).
#pragma once

#include "nav/analysis/allan.hpp"
#include "nav/analysis/noise_fit.hpp"

#include <QSize>
#include <QString>

#include <vector>

namespace footnav::ui {

/// One axis: its Allan curve and the terms fitted to it.
struct AllanPlotSeries {
  QString name;  ///< e.g. "gx"
  analysis::AllanCurve curve;
  analysis::NoiseTerms terms;
};

/// Draws every series' Allan deviation (solid, with markers) and, in the same colour,
/// dashed lines of the fitted terms (slopes -1, -1/2, 0, +1/2) over the region each was
/// fitted to, extended by half a decade each side within the curve's range. The format
/// follows the file suffix: .png or .svg. Returns false with a message in `error`.
[[nodiscard]] bool renderAllanPlot(const std::vector<AllanPlotSeries>& series, const QString& title,
                                   const QString& path, QString* error,
                                   QSize size = QSize(1100, 750));

}  // namespace footnav::ui
