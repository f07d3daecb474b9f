// One time plot (QtCharts, software rendering): lines filled by decimating
// callbacks (two points per pixel column at most), optional shaded bands
// (stance intervals), horizontal threshold lines, and the shared time cursor
// as a scene item so moving it repaints a sliver, not the chart. QtCharts
// lays out the axes, grid and legend; the lines themselves are one scene item
// (SeriesLines, time_chart.cpp) drawn as QtCharts draws them, pixel for pixel.
#pragma once

#include <QChartView>
#include <QGraphicsLineItem>
#include <QLineSeries>
#include <QPointF>
#include <QValueAxis>

#include <functional>
#include <vector>

namespace footnav::ui {

class SeriesLines;

class TimeChart : public QChartView {
  Q_OBJECT
 public:
  /// Fills `out` with the decimated points of one line over [t0, t1].
  using Filler = std::function<void(double t0, double t1, int columns, QList<QPointF>& out)>;
  /// Fills several lines in one pass over the data: outs[k] is the k-th line
  /// of the group (null when that line is hidden).
  using GroupFiller =
      std::function<void(double t0, double t1, int columns, QList<QPointF>* const* outs)>;
  struct Band {
    double t0 = 0.0;
    double t1 = 0.0;
  };
  using BandFiller = std::function<void(double t0, double t1, std::vector<Band>& out)>;
  struct HLine {
    double value = 0.0;
    QColor color;
    QString label;
    bool secondary = false;
  };

  TimeChart(const QString& title, const QString& yLabel, QWidget* parent = nullptr);

  /// Adds a line; returns its index.
  int addLine(const QString& name, const QColor& color, bool secondary = false, qreal width = 1.3);
  void setFiller(int line, Filler filler);
  /// One filler for `lines` (each line takes either this or its own filler).
  void setGroupFiller(std::vector<int> lines, GroupFiller filler);
  void setLineVisible(int line, bool visible);
  void setSecondaryAxis(const QString& label);
  void setFixedRange(double lo, double hi, bool secondary = false);
  void setMinSpan(double span, bool secondary = false);
  void setHLines(std::vector<HLine> lines);
  void setBands(BandFiller filler) { m_bands = std::move(filler); }
  void setLegendVisible(bool visible);
  void setEmptyText(const QString& text);

  /// Re-decimates every line over [t0, t1] and rescales y.
  void refresh(double t0, double t1);
  /// Moves the cursor line (cheap: one scene item).
  void setCursorTime(double t);
  [[nodiscard]] double cursorTime() const { return m_cursor; }
  [[nodiscard]] int lineCount() const { return static_cast<int>(m_lines.size()); }
  [[nodiscard]] int pointCount(int line) const;
  [[nodiscard]] QPointF timeRange() const { return {m_t0, m_t1}; }

 signals:
  /// The user clicked or dragged at time t.
  void cursorRequested(double t);

 protected:
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  struct Line {
    QLineSeries* series = nullptr;
    Filler filler;
    bool secondary = false;
    bool visible = true;
  };
  void placeCursor();
  void applyRange(QValueAxis* axis, bool secondary, const QList<QList<QPointF>>& pts);
  /// Sets [lo, hi] with ticks every niceTickStep(lo, hi, maxTicks) from 0.
  static void setRoundRange(QValueAxis* axis, double lo, double hi, int maxTicks);
  [[nodiscard]] double timeAt(double sceneX) const;
  [[nodiscard]] double xAt(double t) const;

  QValueAxis* m_axisX;
  QValueAxis* m_axisY;
  QValueAxis* m_axisY2 = nullptr;
  std::vector<Line> m_lines;
  struct Group {
    std::vector<int> lines;
    GroupFiller filler;
  };
  std::vector<Group> m_groups;
  std::vector<HLine> m_hlines;
  BandFiller m_bands;
  std::vector<Band> m_bandCache;
  void placeLines();
  SeriesLines* m_seriesLines;  // draws the lines (the series stay empty: legend, axes)
  QGraphicsLineItem* m_cursorItem;
  QGraphicsSimpleTextItem* m_emptyItem;
  double m_t0 = 0.0, m_t1 = 1.0, m_cursor = 0.0;
  bool m_fixed[2] = {false, false};
  double m_fixedLo[2] = {0, 0}, m_fixedHi[2] = {1, 1};
  double m_minSpan[2] = {1e-6, 1e-6};
  bool m_dragging = false;
  QList<QPointF> m_scratch;
};

/// Keeps the plot areas of stacked charts (one above the other) at the same
/// left and right edges, so the shared cursor and the time axes line up
/// whatever the width of each chart's tick labels or a right-hand axis:
/// each chart's margins take up the difference, again whenever a plot area
/// moves. Hidden charts are left out. Owned by the first chart.
void alignTimeCharts(const std::vector<TimeChart*>& charts);

}  // namespace footnav::ui
