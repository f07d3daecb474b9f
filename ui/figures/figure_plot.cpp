#include "ui/figures/figure_plot.hpp"

#include "ui/theme.hpp"

#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <limits>

namespace footnav::ui::figures {
namespace {

const QColor kInk(0x20, 0x20, 0x24);
const QColor kMuted(0x6A, 0x6A, 0x72);
const QColor kGrid(0xE2, 0xE2, 0xE6);
const QColor kFrame(0x9A, 0x9A, 0xA2);

QFont font(double px, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setStyleHint(QFont::SansSerif);
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(px))));
  f.setBold(bold);
  return f;
}

struct Range {
  double lo = 0.0, hi = 1.0;
};

/// Data range of the panel on one axis (finite values, positive on a log axis).
Range dataRange(const Panel& panel, bool xAxis) {
  const bool log = xAxis ? panel.logX : panel.logY;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& s : panel.series) {
    for (const QPointF& pt : s.points) {
      const double v = xAxis ? pt.x() : pt.y();
      if (!std::isfinite(v) || (log && !(v > 0.0))) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (xAxis) {
    for (const auto& [a, b] : panel.bands) {
      lo = std::min(lo, a);
      hi = std::max(hi, b);
    }
  } else {
    for (const HLine& h : panel.hlines) {
      lo = std::min(lo, h.y);
      hi = std::max(hi, h.y);
    }
  }
  if (!(lo <= hi)) return log ? Range{1.0, 10.0} : Range{0.0, 1.0};
  if (log)
    return {std::pow(10.0, std::floor(std::log10(lo))),
            std::pow(10.0, std::ceil(std::log10(hi) + 1e-12))};
  if (hi - lo < 1e-12) {
    const double pad = std::max(std::abs(lo) * 0.1, 1e-3);
    return {lo - pad, hi + pad};
  }
  if (!xAxis) {
    const double pad = (hi - lo) * 0.05;
    return {lo - pad, hi + pad};
  }
  return {lo, hi};
}

double niceStep(double span, int target) {
  const double raw = span / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw) return m * mag;
  }
  return 10.0 * mag;
}

QString tickLabel(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  // As many decimals as the step needs to be exact (0.25 -> 2, 0.025 -> 3).
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
             1e-6 * step * std::pow(10.0, decimals)) {
    ++decimals;
  }
  return QString::number(v, 'f', decimals);
}

/// Maps data to device coordinates inside the plot rectangle.
struct Mapper {
  QRectF r;
  Range x, y;
  bool logX = false, logY = false;
  [[nodiscard]] double fx(double v) const {
    const double a = logX ? std::log10(x.lo) : x.lo;
    const double b = logX ? std::log10(x.hi) : x.hi;
    const double u = logX ? std::log10(v) : v;
    return r.left() + (u - a) / (b - a) * r.width();
  }
  [[nodiscard]] double fy(double v) const {
    const double a = logY ? std::log10(y.lo) : y.lo;
    const double b = logY ? std::log10(y.hi) : y.hi;
    const double u = logY ? std::log10(v) : v;
    return r.bottom() - (u - a) / (b - a) * r.height();
  }
  [[nodiscard]] bool ok(const QPointF& pt) const {
    return std::isfinite(pt.x()) && std::isfinite(pt.y()) && (!logX || pt.x() > 0.0) &&
           (!logY || pt.y() > 0.0);
  }
};

struct Tick {
  double v;
  QString label;  ///< log axes: the exponent, drawn as 10^label
  bool major = true;
};

std::vector<Tick> ticks(const Range& r, bool log, int target) {
  std::vector<Tick> out;
  if (log) {
    const int a = static_cast<int>(std::lround(std::log10(r.lo)));
    const int b = static_cast<int>(std::lround(std::log10(r.hi)));
    const int every = std::max(1, (b - a + 7) / 8);
    for (int e = a; e <= b; ++e) {
      out.push_back(
          {std::pow(10.0, e), (e - a) % every == 0 ? QString::number(e) : QString(), true});
      if (e < b && every == 1) {
        for (int m = 2; m <= 9; ++m) out.push_back({m * std::pow(10.0, e), {}, false});
      }
    }
    return out;
  }
  const double step = niceStep(r.hi - r.lo, target);
  for (double v = std::ceil(r.lo / step - 1e-9) * step; v <= r.hi + step * 1e-9; v += step) {
    out.push_back({v, tickLabel(v, step), true});
  }
  return out;
}

void drawLogLabel(QPainter& p, const QString& exponent, const QPointF& anchor, Qt::Alignment align,
                  double s) {
  const QFont base = font(12.5 * s);
  const QFont sup = font(9.5 * s);
  const double wBase = QFontMetricsF(base).horizontalAdvance(QStringLiteral("10"));
  const double wSup = QFontMetricsF(sup).horizontalAdvance(exponent);
  const double h = QFontMetricsF(base).ascent();
  double x = anchor.x();
  if (align & Qt::AlignHCenter) x -= (wBase + wSup) / 2;
  if (align & Qt::AlignRight) x -= wBase + wSup;
  double y = anchor.y();
  if (align & Qt::AlignVCenter) y += h / 2 - 1 * s;
  if (align & Qt::AlignTop) y += h + 4 * s;
  p.setFont(base);
  p.drawText(QPointF(x, y), QStringLiteral("10"));
  p.setFont(sup);
  p.drawText(QPointF(x + wBase, y - h * 0.45), exponent);
}

void drawSeries(QPainter& p, const Mapper& m, const Series& s, double sc) {
  QPen pen(s.color, s.width * sc, s.dashed ? Qt::DashLine : Qt::SolidLine, Qt::RoundCap,
           Qt::RoundJoin);
  p.setPen(pen);
  p.setBrush(Qt::NoBrush);
  if (s.line) {
    QPolygonF run;
    auto flush = [&] {
      if (run.size() > 1) p.drawPolyline(run);
      run.clear();
    };
    for (const QPointF& pt : s.points) {
      if (!m.ok(pt)) {
        flush();
        continue;
      }
      run << QPointF(m.fx(pt.x()), m.fy(pt.y()));
    }
    flush();
  }
  if (s.markers) {
    p.setPen(Qt::NoPen);
    p.setBrush(s.color);
    const double rad = (s.line ? 2.6 : 6.0) * sc;
    for (const QPointF& pt : s.points) {
      if (!m.ok(pt)) continue;
      const QPointF c(m.fx(pt.x()), m.fy(pt.y()));
      if (s.line) {
        p.drawEllipse(c, rad, rad);
      } else {
        p.drawRect(QRectF(c.x() - rad, c.y() - rad, 2 * rad, 2 * rad));  // start / end squares
      }
    }
  }
}

void drawLegend(QPainter& p, const QRectF& plot, const Panel& panel, double sc) {
  struct Entry {
    QString name;
    QColor color;
    bool dashed, band, marker;
  };
  std::vector<Entry> entries;
  for (const Series& s : panel.series) {
    if (!s.name.isEmpty()) entries.push_back({s.name, s.color, s.dashed, false, !s.line});
  }
  if (!panel.bandLabel.isEmpty() && !panel.bands.empty()) {
    entries.push_back({panel.bandLabel,
                       panel.bandColor.isValid() ? panel.bandColor : theme::stanceColor(), false,
                       true, false});
  }
  if (entries.empty()) return;
  const QFont f = font(12 * sc);
  const QFontMetricsF fm(f);
  double w = 0.0;
  for (const Entry& e : entries) w = std::max(w, fm.horizontalAdvance(e.name));
  const double row = fm.height() + 2 * sc;
  const double swatch = 22 * sc;
  const QRectF box(plot.right() - w - swatch - 18 * sc, plot.top() + 6 * sc, w + swatch + 12 * sc,
                   row * static_cast<double>(entries.size()) + 6 * sc);
  p.setPen(QPen(kGrid, 1 * sc));
  p.setBrush(QColor(255, 255, 255, 225));
  p.drawRect(box);
  p.setFont(f);
  double y = box.top() + 3 * sc;
  for (const Entry& e : entries) {
    const double cy = y + row / 2;
    if (e.marker) {
      p.setPen(Qt::NoPen);
      p.setBrush(e.color);
      p.drawRect(QRectF(box.left() + 5 * sc + swatch / 2 - 7 * sc, cy - 4 * sc, 8 * sc, 8 * sc));
    } else if (e.band) {
      p.setPen(Qt::NoPen);
      p.setBrush(e.color);
      p.drawRect(QRectF(box.left() + 5 * sc, cy - 5 * sc, swatch - 4 * sc, 10 * sc));
    } else {
      p.setPen(QPen(e.color, 2.2 * sc, e.dashed ? Qt::DashLine : Qt::SolidLine));
      p.drawLine(QPointF(box.left() + 5 * sc, cy), QPointF(box.left() + swatch, cy));
    }
    p.setPen(kInk);
    p.drawText(QRectF(box.left() + swatch + 5 * sc, y, w + 4 * sc, row),
               Qt::AlignLeft | Qt::AlignVCenter, e.name);
    y += row;
  }
}

void paintPanel(QPainter& p, const QRectF& area, const Panel& panel, double sc) {
  const QRectF plot = area.adjusted(78 * sc, 28 * sc, -14 * sc, -52 * sc);
  Range rx =
      panel.xRange ? Range{panel.xRange->first, panel.xRange->second} : dataRange(panel, true);
  Range ry =
      panel.yRange ? Range{panel.yRange->first, panel.yRange->second} : dataRange(panel, false);
  if (panel.equalAspect && !panel.logX && !panel.logY) {
    // Widen the narrower axis so a metre is as long on both.
    const double kx = (rx.hi - rx.lo) / plot.width();
    const double ky = (ry.hi - ry.lo) / plot.height();
    if (kx > ky) {
      const double c = (ry.lo + ry.hi) / 2, h = kx * plot.height() / 2;
      ry = {c - h, c + h};
    } else {
      const double c = (rx.lo + rx.hi) / 2, h = ky * plot.width() / 2;
      rx = {c - h, c + h};
    }
  }
  const Mapper m{plot, rx, ry, panel.logX, panel.logY};

  p.setFont(font(14 * sc, true));
  p.setPen(kInk);
  p.drawText(QRectF(plot.left(), area.top(), plot.width(), 26 * sc),
             Qt::AlignLeft | Qt::AlignVCenter, panel.title);

  // Grid and ticks.
  const auto tx = ticks(rx, panel.logX, std::max(3, static_cast<int>(plot.width() / (90 * sc))));
  const auto ty = ticks(ry, panel.logY, std::max(3, static_cast<int>(plot.height() / (45 * sc))));
  p.setFont(font(12.5 * sc));
  for (const Tick& t : tx) {
    const double x = m.fx(t.v);
    if (x < plot.left() - 0.5 || x > plot.right() + 0.5) continue;
    p.setPen(QPen(kGrid, (t.major ? 1.0 : 0.6) * sc));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    if (t.label.isEmpty()) continue;
    p.setPen(kInk);
    if (panel.logX) {
      drawLogLabel(p, t.label, QPointF(x, plot.bottom()), Qt::AlignHCenter | Qt::AlignTop, sc);
      p.setFont(font(12.5 * sc));
    } else {
      p.drawText(QRectF(x - 50 * sc, plot.bottom() + 3 * sc, 100 * sc, 18 * sc),
                 Qt::AlignHCenter | Qt::AlignTop, t.label);
    }
  }
  for (const Tick& t : ty) {
    const double y = m.fy(t.v);
    if (y < plot.top() - 0.5 || y > plot.bottom() + 0.5) continue;
    p.setPen(QPen(kGrid, (t.major ? 1.0 : 0.6) * sc));
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    if (t.label.isEmpty()) continue;
    p.setPen(kInk);
    if (panel.logY) {
      drawLogLabel(p, t.label, QPointF(plot.left() - 5 * sc, y), Qt::AlignRight | Qt::AlignVCenter,
                   sc);
      p.setFont(font(12.5 * sc));
    } else {
      p.drawText(QRectF(plot.left() - 76 * sc, y - 9 * sc, 71 * sc, 18 * sc),
                 Qt::AlignRight | Qt::AlignVCenter, t.label);
    }
  }
  // Axis titles.
  p.setFont(font(13 * sc));
  p.setPen(kInk);
  p.drawText(QRectF(plot.left(), plot.bottom() + 26 * sc, plot.width(), 22 * sc),
             Qt::AlignHCenter | Qt::AlignVCenter, panel.xLabel);
  p.save();
  p.translate(area.left() + 12 * sc, plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-plot.height() / 2, -10 * sc, plot.height(), 20 * sc), Qt::AlignCenter,
             panel.yLabel);
  p.restore();

  // Data, clipped to the plot.
  p.save();
  p.setClipRect(plot);
  p.setPen(Qt::NoPen);
  p.setBrush(panel.bandColor.isValid() ? panel.bandColor : theme::stanceColor());
  for (const auto& [a, b] : panel.bands) {
    const double xa = std::max(plot.left(), m.fx(a));
    const double xb = std::min(plot.right(), m.fx(b));
    if (xb > xa - 0.5)
      p.drawRect(QRectF(xa, plot.top(), std::max(xb - xa, 0.8 * sc), plot.height()));
  }
  for (std::size_t i = 0; i < panel.hlines.size(); ++i) {
    const HLine& h = panel.hlines[i];
    p.setPen(QPen(h.color, 1.2 * sc, Qt::DashLine));
    const double y = m.fy(h.y);
    p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    if (!h.label.isEmpty()) {
      // Labels alternate above and below their line, so two close thresholds stay legible.
      p.setFont(font(11 * sc));
      const bool below = i % 2 == 0 && panel.hlines.size() > 1;
      p.drawText(
          QRectF(plot.left() + 4 * sc, below ? y + 1 * sc : y - 17 * sc, plot.width() / 2, 16 * sc),
          Qt::AlignLeft | (below ? Qt::AlignTop : Qt::AlignBottom), h.label);
    }
  }
  for (const Series& s : panel.series) drawSeries(p, m, s, sc);
  p.restore();

  p.setPen(QPen(kFrame, 1.0 * sc));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot);
  drawLegend(p, plot, panel, sc);
  if (!panel.note.isEmpty()) {
    p.setFont(font(12 * sc));
    p.setPen(kMuted);
    p.drawText(plot.adjusted(8 * sc, 6 * sc, -8 * sc, -6 * sc), Qt::AlignLeft | Qt::AlignBottom,
               panel.note);
  }
}

}  // namespace

void paintFigure(QPainter& p, const QRectF& area, const Figure& fig, double scale) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  p.fillRect(area, Qt::white);
  const double sc = scale;
  p.setPen(kInk);
  p.setFont(font(19 * sc, true));
  const QString head =
      fig.number.isEmpty() ? fig.caption : fig.number + QStringLiteral(". ") + fig.caption;
  p.drawText(QRectF(area.left() + 14 * sc, area.top() + 6 * sc, area.width() - 28 * sc, 28 * sc),
             Qt::AlignLeft | Qt::AlignVCenter, head);
  double top = area.top() + 36 * sc;
  if (!fig.source.isEmpty()) {
    p.setPen(kMuted);
    p.setFont(font(12.5 * sc));
    p.drawText(QRectF(area.left() + 14 * sc, top - 2 * sc, area.width() - 28 * sc, 20 * sc),
               Qt::AlignLeft | Qt::AlignVCenter, fig.source);
    top += 20 * sc;
  }
  const int n = static_cast<int>(fig.panels.size());
  if (n > 0) {
    const int cols = std::clamp(fig.columns, 1, n);
    const int rows = (n + cols - 1) / cols;
    const double w = area.width() / cols;
    const double h = (area.bottom() - top - 4 * sc) / rows;
    for (int i = 0; i < n; ++i) {
      const QRectF cell(area.left() + (i % cols) * w, top + (i / cols) * h, w, h);
      paintPanel(p, cell, fig.panels[static_cast<std::size_t>(i)], sc);
    }
  }
  p.restore();
}

bool writeFigure(const Figure& fig, const QString& path, const QString& format, QSize size,
                 QString* error) {
  auto fail = [&](const QString& what) {
    if (error) *error = path + QStringLiteral(": ") + what;
    return false;
  };
  const double sc = std::min(size.width() / 1200.0, size.height() / 800.0);
  const QRectF area(QPointF(0, 0), QSizeF(size));
  if (format == QLatin1String("png")) {
    QImage img(size, QImage::Format_RGB32);
    img.fill(Qt::white);
    {
      QPainter p(&img);
      paintFigure(p, area, fig, sc);
    }
    if (!img.save(path, "PNG")) return fail(QStringLiteral("cannot write the PNG file"));
    return true;
  }
  if (format == QLatin1String("svg")) {
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(size);
    svg.setViewBox(QRect(QPoint(0, 0), size));
    svg.setTitle(fig.number + QStringLiteral(". ") + fig.caption);
    QPainter p;
    if (!p.begin(&svg)) return fail(QStringLiteral("cannot write the SVG file"));
    paintFigure(p, area, fig, sc);
    p.end();
    if (!QFileInfo::exists(path)) return fail(QStringLiteral("cannot write the SVG file"));
    return true;
  }
  if (format == QLatin1String("pdf")) {
    QPdfWriter pdf(path);
    pdf.setTitle(fig.number + QStringLiteral(". ") + fig.caption);
    pdf.setPageLayout(QPageLayout(QPageSize(QSizeF(size) * 0.25, QPageSize::Millimeter),
                                  QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    pdf.setResolution(102);  // 4 device pixels per mm: the page is `size` device pixels
    QPainter p;
    if (!p.begin(&pdf)) return fail(QStringLiteral("cannot write the PDF file"));
    const QRectF page(QPointF(0, 0), QSizeF(pdf.width(), pdf.height()));
    paintFigure(p, page, fig, std::min(page.width() / 1200.0, page.height() / 800.0));
    p.end();
    if (!QFileInfo::exists(path)) return fail(QStringLiteral("cannot write the PDF file"));
    return true;
  }
  return fail(QStringLiteral("unknown format '%1' (png, svg or pdf)").arg(format));
}

namespace {

/// Min/max per column over a run without gaps.
void decimateRun(const QList<QPointF>& pts, qsizetype from, qsizetype to, int columns,
                 QList<QPointF>& out) {
  const double t0 = pts[from].x();
  const double t1 = pts[to - 1].x();
  if (to - from <= 4 * columns || !(t1 > t0)) {
    for (qsizetype i = from; i < to; ++i) out << pts[i];
    return;
  }
  qsizetype i = from;
  for (int c = 0; c < columns && i < to; ++c) {
    const double edge = t0 + (t1 - t0) * (c + 1) / columns;
    qsizetype lo = i, hi = i;
    for (; i < to && (pts[i].x() <= edge || c == columns - 1); ++i) {
      if (pts[i].y() < pts[lo].y()) lo = i;
      if (pts[i].y() > pts[hi].y()) hi = i;
    }
    out << pts[std::min(lo, hi)];
    if (lo != hi) out << pts[std::max(lo, hi)];
  }
}

}  // namespace

QList<QPointF> decimate(const QList<QPointF>& pts, int columns) {
  if (columns < 1 || pts.size() <= 4 * columns) return pts;
  const double span = pts.back().x() - pts.front().x();
  if (!(span > 0.0)) return pts;
  // Runs between NaN gaps are decimated apart (a wrapped angle never joins +180 to -180).
  QList<QPointF> out;
  out.reserve(2 * columns + 16);
  qsizetype i = 0;
  while (i < pts.size()) {
    if (!std::isfinite(pts[i].y())) {
      if (!out.isEmpty() && std::isfinite(out.back().y())) out << pts[i];
      ++i;
      continue;
    }
    qsizetype j = i;
    while (j < pts.size() && std::isfinite(pts[j].y())) ++j;
    const double share = (pts[j - 1].x() - pts[i].x()) / span;
    decimateRun(pts, i, j, std::max(1, static_cast<int>(std::ceil(share * columns))), out);
    i = j;
  }
  return out;
}

}  // namespace footnav::ui::figures
