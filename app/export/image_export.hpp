// Screenshots of the whole window or one panel (issue 6, "Export"), PNG or
// SVG. The caller paints: the window passes a callback that renders a widget
// (`[w](QPainter& p) { w->render(&p); }`), so this stays QtGui-only and
// knows nothing of widgets. PNG is a QImage at `pixelRatio` x the logical
// size (2 gives a sharp image from a HiDPI screen); SVG is QSvgGenerator,
// vector where the painter draws vectors.
#pragma once

#include <QColor>
#include <QSize>
#include <QString>

#include <functional>
#include <optional>

class QPainter;

namespace footnav::app {

using PaintCallback = std::function<void(QPainter&)>;

enum class ImageFormat { Png, Svg };

/// By the suffix: .png, .svg (case-insensitive); nullopt otherwise.
[[nodiscard]] std::optional<ImageFormat> imageFormatForPath(const QString& path);

struct ImageExportOptions {
  std::optional<ImageFormat> format;  ///< default: by the file suffix
  double pixelRatio = 1.0;            ///< PNG: pixels per logical unit
  QColor background = Qt::white;      ///< filled first; Qt::transparent keeps alpha (PNG)
  QString title;                      ///< SVG <title>
  QString description;                ///< SVG <desc>
};

struct ImageExportResult {
  bool ok = false;
  QString message;  ///< one sentence: what was written, or why not
};

/// Paints `paint` onto a `size` (logical units) canvas and writes it to `path`.
[[nodiscard]] ImageExportResult exportImage(const QString& path, const QSize& size,
                                            const PaintCallback& paint,
                                            const ImageExportOptions& options = {});

}  // namespace footnav::app
