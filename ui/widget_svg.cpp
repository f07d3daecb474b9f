#include "ui/widget_svg.hpp"

#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QImage>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QSvgRenderer>
#include <QWidget>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace footnav::ui {
namespace {

class WidgetSvgText {
  Q_DECLARE_TR_FUNCTIONS(WidgetSvgText)
};

/// `w`'s own painting (no children) as a QSvgGenerator document.
QByteArray ownSvg(QWidget* w) {
  QByteArray bytes;
  QBuffer buf(&bytes);
  buf.open(QIODevice::WriteOnly);
  QSvgGenerator gen;
  gen.setOutputDevice(&buf);
  gen.setSize(w->size());
  gen.setViewBox(QRect(QPoint(0, 0), w->size()));
  // The screen's resolution: at QSvgGenerator's default 72 dpi a 9 pt font is
  // laid out 9 px tall, where the window (and its PNG) has it 12 px.
  gen.setResolution(w->logicalDpiY());
  {
    QPainter p(&gen);
    w->render(&p, QPoint(), QRegion(), QWidget::DrawWindowBackground);
  }
  return bytes;
}

QImage ownRaster(QWidget* w, const QRect& part, bool children) {
  QImage img(part.size(), QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::transparent);
  QPainter p(&img);
  w->render(&p, QPoint(), QRegion(part),
            children ? QWidget::DrawWindowBackground | QWidget::DrawChildren
                     : QWidget::RenderFlags(QWidget::DrawWindowBackground));
  return img;
}

/// The document rendered back (as a viewer would, with Qt's own renderer).
QImage renderBack(const QByteArray& svg, const QSize& size) {
  QImage img(size, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::transparent);
  QSvgRenderer r(svg);
  if (!r.isValid()) return {};
  QPainter p(&img);
  r.render(&p, QRectF(QPointF(0, 0), QSizeF(size)));
  return img;
}

/// Whether two renderings of a widget look alike: over white, in 4 px cells
/// (antialiasing and hinting differ freely), no cell off by more than 40.
bool alike(const QImage& a, const QImage& b) {
  if (a.size() != b.size() || a.isNull() || b.isNull()) return false;
  auto onWhite = [](const QImage& img) {
    QImage out(img.size(), QImage::Format_RGB32);
    out.fill(Qt::white);
    QPainter p(&out);
    p.drawImage(0, 0, img);
    return out;
  };
  const QSize cells(std::max(1, a.width() / 4), std::max(1, a.height() / 4));
  const QImage sa = onWhite(a).scaled(cells, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  const QImage sb = onWhite(b).scaled(cells, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  for (int y = 0; y < cells.height(); ++y) {
    for (int x = 0; x < cells.width(); ++x) {
      const QRgb pa = sa.pixel(x, y), pb = sb.pixel(x, y);
      if (std::abs(qRed(pa) - qRed(pb)) > 40 || std::abs(qGreen(pa) - qGreen(pb)) > 40 ||
          std::abs(qBlue(pa) - qBlue(pb)) > 40)
        return false;
    }
  }
  return true;
}

/// The elements of a QSvgGenerator document (between <svg ...> and </svg>,
/// without its title and description), their ids made unique by `prefix`.
QByteArray body(const QByteArray& doc, const QByteArray& prefix) {
  const qsizetype open = doc.indexOf("<svg");
  const qsizetype start = open < 0 ? -1 : doc.indexOf('>', open);
  const qsizetype end = doc.lastIndexOf("</svg>");
  if (start < 0 || end < start) return {};
  QByteArray b = doc.mid(start + 1, end - start - 1);
  for (const char* tag : {"title", "desc"}) {
    const QByteArray o = QByteArray("<") + tag + '>', c = QByteArray("</") + tag + '>';
    const qsizetype i = b.indexOf(o), j = b.indexOf(c);
    if (i >= 0 && j > i) b.remove(i, j + c.size() - i);
  }
  b.replace("id=\"", "id=\"" + prefix);
  b.replace("url(#", "url(#" + prefix);
  b.replace("xlink:href=\"#", "xlink:href=\"#" + prefix);
  return b;
}

QByteArray imageElement(const QImage& img, const QPoint& at) {
  QByteArray png;
  QBuffer buf(&png);
  buf.open(QIODevice::WriteOnly);
  img.save(&buf, "PNG");
  return QByteArray("<image x=\"") + QByteArray::number(at.x()) + "\" y=\"" +
         QByteArray::number(at.y()) + "\" width=\"" + QByteArray::number(img.width()) +
         "\" height=\"" + QByteArray::number(img.height()) +
         "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64," + png.toBase64() +
         "\" />\n";
}

struct Writer {
  QByteArray out;
  int ids = 0;
  WidgetSvgStats stats;

  /// `w` at `offset` (in the document), `visible` its part an ancestor shows
  /// (in w's coordinates).
  void widget(QWidget* w, const QPoint& offset, const QRect& visible) {
    const QRect full = w->rect();
    if (visible.isEmpty()) return;
    if (visible != full) {
      // Cut by an ancestor (a scroll area's content): what of its own
      // painting shows, as a PNG; its children as any other.
      ++stats.cropped;
      out += imageElement(ownRaster(w, visible, false), offset + visible.topLeft());
    } else if (const QByteArray doc = ownSvg(w);
               alike(ownRaster(w, full, false), renderBack(doc, full.size()))) {
      ++stats.vector;
      const QByteArray prefix = "w" + QByteArray::number(++ids) + "_";
      out += "<g transform=\"translate(" + QByteArray::number(offset.x()) + "," +
             QByteArray::number(offset.y()) + ")\">\n" + body(doc, prefix) + "</g>\n";
    } else {
      ++stats.raster;
      out += imageElement(ownRaster(w, full, false), offset);
    }
    for (QObject* o : w->children()) {  // in stacking order, bottom first
      auto* c = qobject_cast<QWidget*>(o);
      if (c == nullptr || c->isWindow() || !c->isVisible()) continue;
      const QRect g = c->geometry();
      widget(c, offset + g.topLeft(), visible.intersected(g).translated(-g.topLeft()));
    }
  }
};

}  // namespace

QByteArray widgetSvg(QWidget* widget, const QString& title, const QString& description,
                     WidgetSvgStats* stats) {
  Writer w;
  w.widget(widget, QPoint(), widget->rect());
  if (stats != nullptr) *stats = w.stats;
  const QSize s = widget->size();
  auto esc = [](const QString& t) { return t.toHtmlEscaped().toUtf8(); };
  QByteArray doc = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  doc += "<svg width=\"" + QByteArray::number(s.width()) + "\" height=\"" +
         QByteArray::number(s.height()) + "\" viewBox=\"0 0 " + QByteArray::number(s.width()) +
         " " + QByteArray::number(s.height()) +
         "\" xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
         "version=\"1.2\" baseProfile=\"tiny\">\n";
  doc += "<title>" + esc(title) + "</title>\n<desc>" + esc(description) + "</desc>\n";
  doc += w.out;
  doc += "</svg>\n";
  return doc;
}

app::ImageExportResult exportWidgetSvg(QWidget* widget, const QString& path, const QString& title) {
  app::ImageExportResult res;
  const QString shown = QDir::toNativeSeparators(path);
  if (widget == nullptr || widget->size().isEmpty()) {
    res.message = WidgetSvgText::tr("There is nothing to export: the panel has no size.");
    return res;
  }
  const QByteArray bytes = widgetSvg(
      widget, title, WidgetSvgText::tr("footnav %1").arg(QCoreApplication::applicationVersion()));
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    res.message = WidgetSvgText::tr("Could not write %1: %2.").arg(shown, f.errorString());
    return res;
  }
  res.ok = true;
  res.message = WidgetSvgText::tr("Saved %1.").arg(shown);
  return res;
}

}  // namespace footnav::ui
