// A figure of one or more plot panels drawn with QPainter alone (QtGui: no widgets,
// no QApplication, any thread), in the window's colours (ui/theme.hpp): lines,
// markers, shaded bands (stance), horizontal reference lines, linear or log axes,
// an optional equal aspect (tracks), a legend per panel. Written as PNG, SVG or a
// PDF page; used by `footnav-cli figures` and the window's "Export paper figures".
#pragma once

#include <QColor>
#include <QList>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>

#include <optional>
#include <utility>
#include <vector>

class QPainter;

namespace footnav::ui::figures {

struct Series {
  QString name;  ///< legend entry; empty: not in the legend
  QColor color;
  QList<QPointF> points;  ///< NaN y breaks the line
  bool dashed = false;
  bool markers = false;  ///< a dot at every point (short curves: Allan deviation)
  bool line = true;
  double width = 1.4;  ///< px at the reference size (1200 x 800)
};

struct HLine {
  double y = 0.0;
  QColor color;
  QString label;
};

struct Panel {
  QString title;
  QString xLabel;
  QString yLabel;
  bool logX = false;
  bool logY = false;
  bool equalAspect = false;  ///< one metre is as long on both axes
  std::vector<Series> series;
  std::vector<std::pair<double, double>> bands;  ///< x ranges shaded (stance)
  QColor bandColor;                              ///< default theme::stanceColor()
  QString bandLabel;                             ///< legend entry of the bands
  std::vector<HLine> hlines;
  std::optional<std::pair<double, double>> xRange, yRange;
  QString note;  ///< grey text in the panel's corner (e.g. "no magnetometer")
};

struct Figure {
  QString number;   ///< "Figure 8"
  QString caption;  ///< what it shows
  QString source;   ///< the data it was made from (a second, smaller title line)
  std::vector<Panel> panels;
  int columns = 1;
};

/// Paints `fig` into `area` of any device; `scale` multiplies every pen width and
/// font size (1 at 1200 x 800 pixels).
void paintFigure(QPainter& p, const QRectF& area, const Figure& fig, double scale);

/// Writes `fig` to `path` as "png", "svg" or "pdf" (one page). False with a message.
[[nodiscard]] bool writeFigure(const Figure& fig, const QString& path, const QString& format,
                               QSize size, QString* error);

/// Min/max decimation of a time series to about `columns` x 2 points (keeps
/// every extreme a pixel column shows); shorter series are returned as they are.
[[nodiscard]] QList<QPointF> decimate(const QList<QPointF>& pts, int columns);

}  // namespace footnav::ui::figures
