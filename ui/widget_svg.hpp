// A widget tree as SVG that looks like its PNG (issue 15). QSvgGenerator
// writes no clip paths (Qt 6.4), and QWidget::render into it relies on clips
// everywhere: each widget is clipped to its rectangle, a scroll area to its
// viewport, a line edit to its frame, the attitude dial to its circle. Drawn
// through it whole, the window came out with content spilling over its
// neighbours (the menu bar and the timeline painted over, a quarter of the
// window blue). Here each widget is drawn on its own, placed with a
// translate: vector where its own SVG, rendered back, matches its raster
// (most widgets: text, lines, the plots' axes), an embedded PNG of it where it
// does not (what relies on a clip inside the widget), and a PNG of the visible
// part for a widget an ancestor cuts (a scroll area's content).
#pragma once

#include "app/export/image_export.hpp"

#include <QByteArray>
#include <QString>

class QWidget;

namespace footnav::ui {

struct WidgetSvgStats {
  int vector = 0;   ///< widgets drawn as SVG elements
  int raster = 0;   ///< widgets embedded as PNG (their own painting did not survive SVG)
  int cropped = 0;  ///< widgets cut by an ancestor, embedded as PNG of the visible part
};

/// The SVG document of `widget` and its visible children.
[[nodiscard]] QByteArray widgetSvg(QWidget* widget, const QString& title,
                                   const QString& description = {},
                                   WidgetSvgStats* stats = nullptr);

/// Writes widgetSvg() to `path` atomically; the sentence for the banner.
[[nodiscard]] app::ImageExportResult exportWidgetSvg(QWidget* widget, const QString& path,
                                                     const QString& title);

}  // namespace footnav::ui
