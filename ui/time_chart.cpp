#include "ui/time_chart.hpp"

#include "ui/decimate.hpp"
#include "ui/theme.hpp"

#include <QElapsedTimer>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QLegendMarker>
#include <QMouseEvent>
#include <QPainter>
#include <QPen>
#include <QPointer>
#include <QStringList>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <vector>

namespace footnav::ui {

/// The chart's lines, drawn as QtCharts' LineChartItem draws a solid line
/// (the same geometry, clip and one QPainter::drawLine per segment), without
/// what LineChartItem does at every new set of points: outlining the whole
/// line with QPainterPathStroker for its hover shape (the hour's 26 lines:
/// 7.6e7 instructions and fresh memory for each). Above the chart, below the
/// cursor; not interactive, as the series were not.
class SeriesLines : public QGraphicsItem {
 public:
  struct Line {
    QPen pen;
    bool visible = true;
    bool secondary = false;
    QList<QPointF> data;  // time, value
    QList<QPointF> geom;  // in this item's coordinates
  };
  std::vector<Line> lines;

  /// Places the item on the plot area and maps every line into it
  /// (XYDomain::calculateGeometryPoints).
  void place(const QRectF& plot, double x0, double x1, const double (&y0)[2],
             const double (&y1)[2]) {
    prepareGeometryChange();
    setPos(plot.topLeft());
    m_size = plot.size();
    for (Line& l : lines) {
      l.geom.clear();
      const int k = l.secondary ? 1 : 0;
      const double xd = x1 - x0, yd = y1[k] - y0[k];
      if (qFuzzyIsNull(xd) || qFuzzyIsNull(yd)) continue;
      const double deltaX = m_size.width() / xd, deltaY = m_size.height() / yd;
      l.geom.resize(l.data.size());
      for (qsizetype i = 0; i < l.data.size(); ++i) {
        const double x = (l.data[i].x() - x0) * deltaX;
        const double y = m_size.height() - (l.data[i].y() - y0[k]) * deltaY;
        l.geom[i] = QPointF(x, y);
      }
    }
    update();
  }

  [[nodiscard]] QRectF boundingRect() const override { return {QPointF(0, 0), m_size}; }

  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) override {
    // LineChartItem::paint's clip: half a pixel more where the plot area
    // edges fall, never past it.
    QRectF clipRect(QPointF(0, 0), m_size);
    const qreal x1 = pos().x() - int(pos().x());
    const qreal y1 = pos().y() - int(pos().y());
    const qreal x2 = (clipRect.width() + 0.5) - int(clipRect.width() + 0.5);
    const qreal y2 = (clipRect.height() + 0.5) - int(clipRect.height() + 0.5);
    clipRect.adjust(-x1, -y1, qMax(x1, x2), qMax(y1, y2));
    // Only the segments across the exposed columns: moving the cursor exposes
    // a sliver, and the points are in time order (ItemUsesExtendedStyleOption).
    const QRectF exposed = option->exposedRect.adjusted(-2, 0, 2, 0);
    const auto byX = [](const QPointF& p, double x) { return p.x() < x; };
    for (const Line& l : lines) {
      if (!l.visible || l.geom.size() < 2) continue;
      auto first = std::lower_bound(l.geom.cbegin(), l.geom.cend(), exposed.left(), byX);
      auto last = std::lower_bound(first, l.geom.cend(), exposed.right(), byX);
      if (first != l.geom.cbegin()) --first;
      if (last != l.geom.cend()) ++last;
      const qsizetype i0 = first - l.geom.cbegin(), i1 = last - l.geom.cbegin();
      if (i1 - i0 < 2) continue;
      painter->save();
      painter->setPen(l.pen);
      painter->setClipRect(clipRect);
      // One call for all segments: each is still rasterised on its own, as
      // drawLine does, without a call's overhead per segment.
      m_segments.resize(i1 - i0 - 1);
      for (qsizetype i = i0 + 1; i < i1; ++i)
        m_segments[i - i0 - 1] = QLineF(l.geom[i - 1], l.geom[i]);
      painter->drawLines(m_segments.constData(), static_cast<int>(m_segments.size()));
      painter->restore();
    }
  }

 private:
  QSizeF m_size;
  QList<QLineF> m_segments;
};

namespace {
/// Chart text is mostly numbers and units: it is set in a Latin face first and
/// the system font after it (CJK characters still fall back glyph by glyph).
/// A CJK system font (Noto Sans CJK) has a line height that, in these short
/// charts, left no room for the y tick labels: Qt Charts drew them as "...".
QFont smallFont(int delta = 0, bool bold = false) {
  QFont f;
  QStringList families{QStringLiteral("DejaVu Sans"), QStringLiteral("Liberation Sans")};
  families.append(f.families().isEmpty() ? QStringList{f.family()} : f.families());
  f.setFamilies(families);
  f.setPointSizeF(std::max(6.0, f.pointSizeF() - 1.5 + delta));
  f.setBold(bold);
  return f;
}
}  // namespace

TimeChart::TimeChart(const QString& title, const QString& yLabel, QWidget* parent)
    // Our chart goes in through the constructor: QChartView(QWidget*) makes a
    // default chart, and setChart() releases it without deleting it (Qt docs),
    // which LeakSanitizer showed as a leaked chart per panel.
    : QChartView(new QChart, parent), m_axisX(new QValueAxis), m_axisY(new QValueAxis) {
  QChart* c = chart();
  c->setTitle(title);
  c->setTitleFont(smallFont(0, true));
  c->setMargins(QMargins(2, 0, 2, 0));
  c->layout()->setContentsMargins(0, 0, 0, 0);
  c->setBackgroundRoundness(0);
  c->setBackgroundVisible(false);  // drawBackground paints the plot and the bands
  c->setAnimationOptions(QChart::NoAnimation);
  c->legend()->setAlignment(Qt::AlignTop);
  c->legend()->setFont(smallFont(-1));
  c->legend()->setMarkerShape(QLegend::MarkerShapeRectangle);
  for (QValueAxis* a : {m_axisX, m_axisY}) {
    a->setLabelsFont(smallFont(-1));
    a->setTitleFont(smallFont(-1));
    // Zero-width pens for the same reason as the cursor's (grid lines are
    // QGraphicsLineItems too, measured every repaint of the plot).
    a->setGridLinePen(QPen(QColor(0xE2, 0xE4, 0xE8), 0.0));
    a->setMinorGridLinePen(QPen(QColor(0xF0, 0xF1, 0xF3), 0.0));
    a->setLinePen(QPen(QColor(0xB0, 0xB4, 0xBA), 0.0));
  }
  // Ticks on round values (multiples of 1, 2, 2.5 or 5 x 10^k from 0), set
  // with each range (setRoundTicks).
  for (QValueAxis* a : {m_axisX, m_axisY}) {
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0.0);
  }
  m_axisX->setLabelFormat(QStringLiteral("%.1f"));
  m_axisY->setLabelFormat(QStringLiteral("%.3g"));
  m_axisY->setTitleText(yLabel);
  c->addAxis(m_axisX, Qt::AlignBottom);
  c->addAxis(m_axisY, Qt::AlignLeft);
  // Aliased lines: software antialiasing of thousands of segments per frame
  // costs more than the whole decimation (measured in bench_window).
  setRenderHint(QPainter::Antialiasing, false);
  setRubberBand(QChartView::NoRubberBand);
  setViewportUpdateMode(QGraphicsView::MinimalViewportUpdate);
  setFrameShape(QFrame::NoFrame);
  setMinimumHeight(72);  // small screens: the dock scrolls below this (MainWindow::buildDocks)
  setCursor(Qt::CrossCursor);

  m_seriesLines = new SeriesLines;
  m_seriesLines->setFlag(QGraphicsItem::ItemUsesExtendedStyleOption);
  m_seriesLines->setZValue(500);
  scene()->addItem(m_seriesLines);
  // The plot area moves when the axes' labels change width: map again.
  connect(c, &QChart::plotAreaChanged, this, [this] { placeLines(); });
  m_cursorItem = new QGraphicsLineItem;
  // Width 0 (one pixel, cosmetic): QGraphicsLineItem outlines any wider pen
  // with a path stroker for its bounding box, at every move.
  QPen pen(theme::cursorColor());
  pen.setWidthF(0.0);
  m_cursorItem->setPen(pen);
  m_cursorItem->setZValue(1000);
  scene()->addItem(m_cursorItem);
  m_emptyItem = new QGraphicsSimpleTextItem;
  m_emptyItem->setBrush(QColor(0x90, 0x94, 0x9A));
  m_emptyItem->setZValue(1001);
  scene()->addItem(m_emptyItem);
}

int TimeChart::addLine(const QString& name, const QColor& color, bool secondary, qreal width) {
  auto* s = new QLineSeries;
  s->setName(name);
  QPen pen(color);
  pen.setWidthF(width);
  pen.setCosmetic(true);
  s->setPen(pen);
  chart()->addSeries(s);
  s->attachAxis(m_axisX);
  s->attachAxis(secondary && m_axisY2 ? m_axisY2 : m_axisY);
  m_lines.push_back(Line{s, {}, secondary, true});
  // Drawn aliased: a width under 1.5 px is one pixel, and a zero-width
  // cosmetic pen takes the raster engine's line fast path (a 1.3 px pen was
  // stroked as a polygon, hypot per segment: a quarter of the live window's CPU).
  QPen drawn = pen;
  drawn.setWidthF(width < 1.5 ? 0.0 : std::round(width));
  m_seriesLines->lines.push_back(SeriesLines::Line{drawn, true, secondary && m_axisY2, {}, {}});
  return static_cast<int>(m_lines.size()) - 1;
}

void TimeChart::setFiller(int line, Filler filler) { m_lines.at(line).filler = std::move(filler); }

void TimeChart::setGroupFiller(std::vector<int> lines, GroupFiller filler) {
  for (int l : lines) m_lines.at(l).filler = {};
  m_groups.push_back(Group{std::move(lines), std::move(filler)});
}

void TimeChart::setLineVisible(int line, bool visible) {
  Line& l = m_lines.at(line);
  l.visible = visible;
  l.series->setVisible(visible);
  m_seriesLines->lines.at(static_cast<std::size_t>(line)).visible = visible;
  m_seriesLines->update();
  // Keep the legend entry so the user can see what is hidden.
  for (QLegendMarker* m : chart()->legend()->markers(l.series)) m->setVisible(true);
}

void TimeChart::setSecondaryAxis(const QString& label) {
  if (m_axisY2) return;
  m_axisY2 = new QValueAxis;
  m_axisY2->setLabelsFont(smallFont(-1));
  m_axisY2->setTitleFont(smallFont(-1));
  m_axisY2->setTitleText(label);
  m_axisY2->setGridLineVisible(false);
  m_axisY2->setLabelFormat(QStringLiteral("%.3g"));
  m_axisY2->setTickType(QValueAxis::TicksDynamic);
  m_axisY2->setTickAnchor(0.0);
  chart()->addAxis(m_axisY2, Qt::AlignRight);
}

void TimeChart::setFixedRange(double lo, double hi, bool secondary) {
  const int k = secondary ? 1 : 0;
  m_fixed[k] = true;
  m_fixedLo[k] = lo;
  m_fixedHi[k] = hi;
  setRoundRange(secondary ? m_axisY2 : m_axisY, lo, hi, 4);
}

void TimeChart::setRoundRange(QValueAxis* axis, double lo, double hi, int maxTicks) {
  if (axis->min() == lo && axis->max() == hi) return;
  const double step = niceTickStep(lo, hi, maxTicks);
  // The anchor is 0, so 0 is a tick exactly; labels print as many decimals
  // as the step has (no "-0.000", no 0.438).
  const QString format = QStringLiteral("%.%1f").arg(stepDecimals(step));
  if (axis->labelFormat() != format) axis->setLabelFormat(format);
  if (axis->tickInterval() != step) axis->setTickInterval(step);
  axis->setRange(lo, hi);
}

void TimeChart::setMinSpan(double span, bool secondary) { m_minSpan[secondary ? 1 : 0] = span; }

void TimeChart::setHLines(std::vector<HLine> lines) {
  m_hlines = std::move(lines);
  viewport()->update();
}

void TimeChart::setLegendVisible(bool visible) { chart()->legend()->setVisible(visible); }

void TimeChart::setEmptyText(const QString& text) {
  m_emptyItem->setText(text);
  placeCursor();
}

int TimeChart::pointCount(int line) const {
  return static_cast<int>(m_seriesLines->lines.at(static_cast<std::size_t>(line)).data.size());
}

void TimeChart::applyRange(QValueAxis* axis, bool secondary, const QList<QList<QPointF>>& pts) {
  const int k = secondary ? 1 : 0;
  if (m_fixed[k]) return;
  YRange r;
  for (std::size_t i = 0; i < m_lines.size(); ++i) {
    if (m_lines[i].secondary == secondary && m_lines[i].visible) r.add(pts[int(i)]);
  }
  for (const HLine& h : m_hlines) {
    if (h.secondary == secondary) r.add(h.value);
  }
  const YRange n = niceRange(r, m_minSpan[k]);
  // As many ticks as the height holds labels (a short plot got "..." labels).
  const int fit = static_cast<int>(chart()->plotArea().height() /
                                   (1.6 * QFontMetricsF(axis->labelsFont()).height()));
  setRoundRange(axis, n.lo, n.hi, std::clamp(fit, 2, 5));
}

void TimeChart::refresh(double t0, double t1) {
  if (!(t1 > t0)) t1 = t0 + 1.0;
  m_t0 = t0;
  m_t1 = t1;
  const int columns = std::max(16, static_cast<int>(chart()->plotArea().width()));
  QList<QList<QPointF>> all;
  all.reserve(static_cast<qsizetype>(m_lines.size()));
  for (Line& l : m_lines) {
    QList<QPointF> pts;
    if (l.filler && l.visible) l.filler(t0, t1, columns, pts);
    all.append(std::move(pts));
  }
  std::vector<QList<QPointF>*> outs;
  for (const Group& g : m_groups) {
    outs.clear();
    bool wanted = false;
    for (int l : g.lines) {
      const bool visible = m_lines[static_cast<std::size_t>(l)].visible;
      outs.push_back(visible ? &all[l] : nullptr);
      wanted = wanted || visible;
    }
    if (wanted) g.filler(t0, t1, columns, outs.data());
  }
  bool any = false;
  for (const QList<QPointF>& pts : all) any = any || !pts.isEmpty();
  setRoundRange(m_axisX, t0, t1,
                std::clamp(static_cast<int>(chart()->plotArea().width() / 70), 2, 8));
  applyRange(m_axisY, false, all);
  if (m_axisY2) applyRange(m_axisY2, true, all);
  // The series stay empty (legend entries, axes); SeriesLines draws the points.
  for (std::size_t i = 0; i < m_lines.size(); ++i) m_seriesLines->lines[i].data = all[int(i)];
  placeLines();
  m_emptyItem->setVisible(!any && !m_emptyItem->text().isEmpty());
  m_bandCache.clear();
  if (m_bands) m_bands(t0, t1, m_bandCache);
  placeCursor();
  // The plot area only (bands, lines): the labels, title and legend around it
  // are text documents, repainted by QtCharts itself when they change.
  viewport()->update(mapFromScene(chart()->plotArea().adjusted(-2, -2, 2, 2)).boundingRect());
}

void TimeChart::placeLines() {
  const double y0[2] = {m_axisY->min(), m_axisY2 ? m_axisY2->min() : 0.0};
  const double y1[2] = {m_axisY->max(), m_axisY2 ? m_axisY2->max() : 1.0};
  m_seriesLines->place(chart()->plotArea(), m_axisX->min(), m_axisX->max(), y0, y1);
}

double TimeChart::xAt(double t) const {
  const QRectF plot = chart()->plotArea();
  return plot.left() + (t - m_t0) / (m_t1 - m_t0) * plot.width();
}

double TimeChart::timeAt(double sceneX) const {
  const QRectF plot = chart()->plotArea();
  if (plot.width() <= 0) return m_t0;
  return m_t0 + (sceneX - plot.left()) / plot.width() * (m_t1 - m_t0);
}

void TimeChart::setCursorTime(double t) {
  if (t == m_cursor) return;
  m_cursor = t;
  placeCursor();
}

void TimeChart::placeCursor() {
  const QRectF plot = chart()->plotArea();
  const double x = xAt(m_cursor);
  const bool inside = m_cursor >= m_t0 && m_cursor <= m_t1 && plot.width() > 0;
  m_cursorItem->setVisible(inside);
  if (inside) m_cursorItem->setLine(x, plot.top(), x, plot.bottom());
  const QRectF tr = m_emptyItem->boundingRect();
  m_emptyItem->setPos(plot.center().x() - tr.width() / 2, plot.center().y() - tr.height() / 2);
}

void TimeChart::drawBackground(QPainter* painter, const QRectF& rect) {
  painter->fillRect(rect, palette().base());
  const QRectF plot = chart()->plotArea();
  painter->fillRect(plot, QColor(0xFF, 0xFF, 0xFF));
  painter->save();
  painter->setClipRect(plot);
  for (const Band& b : m_bandCache) {
    const double x0 = std::max(plot.left(), xAt(b.t0));
    const double x1 = std::min(plot.right(), xAt(b.t1));
    if (x1 >= x0)
      painter->fillRect(QRectF(x0, plot.top(), std::max(1.0, x1 - x0), plot.height()),
                        theme::stanceColor());
  }
  painter->setFont(smallFont(-2));
  const QFontMetricsF fm(painter->font());
  std::vector<QRectF> labels;  // drawn so far: a label that would overlap one moves right
  for (const HLine& h : m_hlines) {
    QValueAxis* a = h.secondary && m_axisY2 ? m_axisY2 : m_axisY;
    if (h.value < a->min() || h.value > a->max()) continue;
    const double y = plot.bottom() - (h.value - a->min()) / (a->max() - a->min()) * plot.height();
    QPen pen(h.color, 1.0, Qt::DashLine);
    painter->setPen(pen);
    painter->drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
    if (!h.label.isEmpty()) {
      QRectF r = fm.boundingRect(h.label);
      r.moveBottomLeft(QPointF(plot.left() + 4, y - 2));
      for (bool moved = true; moved;) {
        moved = false;
        for (const QRectF& o : labels) {
          if (r.intersects(o)) {
            r.moveLeft(o.right() + 8);
            moved = true;
          }
        }
      }
      labels.push_back(r);
      painter->drawText(r.bottomLeft() + QPointF(0, -fm.descent()), h.label);
    }
  }
  painter->restore();
}

void TimeChart::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return QChartView::mousePressEvent(event);
  const QPointF scenePos = mapToScene(event->position().toPoint());
  if (!chart()->plotArea().adjusted(-4, -4, 4, 4).contains(scenePos)) {
    return QChartView::mousePressEvent(event);
  }
  m_dragging = true;
  emit cursorRequested(std::clamp(timeAt(scenePos.x()), m_t0, m_t1));
}

void TimeChart::mouseMoveEvent(QMouseEvent* event) {
  if (!m_dragging) return QChartView::mouseMoveEvent(event);
  const QPointF scenePos = mapToScene(event->position().toPoint());
  emit cursorRequested(std::clamp(timeAt(scenePos.x()), m_t0, m_t1));
}

void TimeChart::mouseReleaseEvent(QMouseEvent* event) {
  m_dragging = false;
  QChartView::mouseReleaseEvent(event);
}

void TimeChart::resizeEvent(QResizeEvent* event) {
  QChartView::resizeEvent(event);
  placeCursor();
}

namespace {

constexpr int kSideMargin = 2;  // TimeChart's own left and right chart margins

class ChartAligner : public QObject {
 public:
  ChartAligner(const std::vector<TimeChart*>& charts, QObject* parent) : QObject(parent) {
    for (TimeChart* c : charts) {
      m_charts.emplace_back(c);
      connect(c->chart(), &QChart::plotAreaChanged, this, &ChartAligner::align);
    }
  }

  void align() {
    if (m_busy) return;
    // A guard against a layout that answers a margin with another plot edge
    // forever: at most 40 margin changes a second.
    if (!m_clock.isValid() || m_clock.elapsed() > 1000) {
      m_clock.start();
      m_changes = 0;
    }
    if (m_changes > 40) return;
    m_busy = true;
    std::vector<QChart*> charts;
    for (const QPointer<TimeChart>& c : m_charts) {
      if (c && c->isVisible() && c->chart()->plotArea().width() > 0) charts.push_back(c->chart());
    }
    // Measured, corrected, measured again: the plot's edges do not follow the
    // margins one for one (the x labels' overhang, the legend), so a few
    // passes, each on the layout as the margins now are (activate(): a
    // plot area of the old margins read with the new ones made the charts
    // chase each other).
    for (int pass = 0; pass < 4 && charts.size() > 1; ++pass) {
      std::vector<std::pair<double, double>> edges;
      double left = -1e9, right = 1e9;
      for (QChart* c : charts) {
        c->layout()->activate();
        auto* view = static_cast<QGraphicsView*>(c->scene()->views().front());
        const QRectF plot = c->plotArea();
        const double x0 = view->mapTo(view->window(), view->mapFromScene(QPointF(0, 0))).x();
        edges.emplace_back(x0 + plot.left(), x0 + plot.right());
        left = std::max(left, edges.back().first);
        right = std::min(right, edges.back().second);
      }
      bool aligned = true;
      std::vector<QMarginsF> want;
      double spareL = 1e9, spareR = 1e9;
      for (std::size_t i = 0; i < charts.size(); ++i) {
        QMarginsF m = charts[i]->margins();
        m.setLeft(std::round(m.left() + left - edges[i].first));
        m.setRight(std::round(m.right() + edges[i].second - right));
        aligned = aligned && std::abs(left - edges[i].first) < 0.75 &&
                  std::abs(edges[i].second - right) < 0.75;
        spareL = std::min(spareL, m.left() - kSideMargin);
        spareR = std::min(spareR, m.right() - kSideMargin);
        want.push_back(m);
      }
      if (aligned) break;
      for (std::size_t i = 0; i < charts.size(); ++i) {
        // As little margin as the widest chart needs (one chart keeps its own).
        QMarginsF m = want[i];
        m.setLeft(std::max<double>(kSideMargin, m.left() - std::max(0.0, spareL)));
        m.setRight(std::max<double>(kSideMargin, m.right() - std::max(0.0, spareR)));
        if (charts[i]->margins() != m.toMargins()) {
          ++m_changes;
          charts[i]->setMargins(m.toMargins());
        }
      }
    }
    m_busy = false;
  }

 private:
  std::vector<QPointer<TimeChart>> m_charts;
  bool m_busy = false;
  QElapsedTimer m_clock;
  int m_changes = 0;
};

}  // namespace

void alignTimeCharts(const std::vector<TimeChart*>& charts) {
  if (charts.size() < 2) return;
  new ChartAligner(charts, charts.front());
}

}  // namespace footnav::ui
