// Allan deviation plot (Qt Charts, offscreen).
#include "ui/allan_plot.hpp"

#include <QApplication>
#include <QChart>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QImage>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QPainter>
#include <QPen>
#include <QSvgGenerator>

#include <algorithm>
#include <cmath>
#include <limits>

namespace footnav::ui {
namespace {

struct LineSpec {
  const analysis::FittedTerm* term;
  const char* label;
};

/// Model deviation of a single term at tau (the IEEE 952 model of NoiseTerms).
double termAdev(int which, double c, double tau) {
  switch (which) {
    case 0:
      return std::sqrt(3.0) * c / tau;  // quantization, slope -1
    case 1:
      return c / std::sqrt(tau);  // white noise, slope -1/2
    case 2:
      return 0.6643 * c;  // bias instability, slope 0
    default:
      return c * std::sqrt(tau / 3.0);  // random walk, slope +1/2
  }
}

QColor seriesColor(int i) {
  static const QColor kColors[] = {QColor(0x1f77b4), QColor(0xd62728), QColor(0x2ca02c),
                                   QColor(0xff7f0e), QColor(0x9467bd), QColor(0x8c564b),
                                   QColor(0xe377c2), QColor(0x17becf), QColor(0x7f7f7f)};
  return kColors[i % 9];
}

void addFittedLines(QChart* chart, const AllanPlotSeries& s, const QColor& color, QLogValueAxis* ax,
                    QLogValueAxis* ay, double& yMin, double& yMax) {
  const analysis::FittedTerm* terms[] = {&s.terms.quantization, &s.terms.whiteNoise,
                                         &s.terms.biasInstability, &s.terms.randomWalk};
  const double tauLo = s.curve.points.front().tau;
  const double tauHi = s.curve.points.back().tau;
  const double ext = std::sqrt(10.0);  // half a decade
  for (int w = 0; w < 4; ++w) {
    const auto& t = *terms[w];
    if (!t.value) continue;
    const double a = std::max(tauLo, t.tauFrom / ext);
    const double b = std::min(tauHi, t.tauTo * ext);
    auto* line = new QLineSeries();
    QPen pen(color);
    pen.setStyle(Qt::DashLine);
    pen.setWidthF(1.5);
    line->setPen(pen);
    for (double tau : {a, b}) {
      const double v = termAdev(w, *t.value, tau);
      line->append(tau, v);
      yMin = std::min(yMin, v);
      yMax = std::max(yMax, v);
    }
    chart->addSeries(line);
    line->attachAxis(ax);
    line->attachAxis(ay);
    for (auto* m : chart->legend()->markers(line)) m->setVisible(false);
  }
}

}  // namespace

bool canRenderCharts() {
  return qobject_cast<QApplication*>(QCoreApplication::instance()) != nullptr;
}

bool renderAllanPlot(const std::vector<AllanPlotSeries>& series, const QString& title,
                     const QString& path, QString* error, QSize size) {
  auto fail = [&](const QString& msg) {
    if (error) *error = msg;
    return false;
  };
  if (!canRenderCharts()) return fail(QStringLiteral("plotting needs a QApplication"));
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
    return fail(path + QStringLiteral(": the plot file must end in .png or .svg"));
  }
  auto* chart = new QChart();
  chart->setTitle(title);
  auto* ax = new QLogValueAxis();
  ax->setBase(10.0);
  ax->setLabelFormat(QStringLiteral("%g"));
  ax->setTitleText(QStringLiteral("averaging time tau [s]"));
  ax->setMinorTickCount(8);
  auto* ay = new QLogValueAxis();
  ay->setBase(10.0);
  ay->setLabelFormat(QStringLiteral("%.0e"));
  ay->setTitleText(QStringLiteral("Allan deviation [rad/s, m/s^2, uT]"));
  ay->setMinorTickCount(8);
  chart->addAxis(ax, Qt::AlignBottom);
  chart->addAxis(ay, Qt::AlignLeft);
  double xMin = std::numeric_limits<double>::infinity(), xMax = 0.0;
  double yMin = std::numeric_limits<double>::infinity(), yMax = 0.0;
  int idx = 0;
  for (const auto& s : series) {
    if (s.curve.points.empty()) continue;
    const QColor color = seriesColor(idx++);
    auto* curve = new QLineSeries();
    curve->setName(s.name);
    curve->setPointsVisible(true);
    QPen pen(color);
    pen.setWidthF(2.0);
    curve->setPen(pen);
    for (const auto& p : s.curve.points) {
      if (!(p.adev > 0.0)) continue;
      curve->append(p.tau, p.adev);
      xMin = std::min(xMin, p.tau);
      xMax = std::max(xMax, p.tau);
      yMin = std::min(yMin, p.adev);
      yMax = std::max(yMax, p.adev);
    }
    chart->addSeries(curve);
    curve->attachAxis(ax);
    curve->attachAxis(ay);
    addFittedLines(chart, s, color, ax, ay, yMin, yMax);
  }
  if (idx == 0 || !(xMax > 0.0) || !(yMax > 0.0)) {
    delete chart;
    return fail(QStringLiteral("nothing to plot"));
  }
  // Whole decades around the data, so the log axes label cleanly.
  ax->setRange(std::pow(10.0, std::floor(std::log10(xMin))),
               std::pow(10.0, std::ceil(std::log10(xMax))));
  ay->setRange(std::pow(10.0, std::floor(std::log10(yMin))),
               std::pow(10.0, std::ceil(std::log10(yMax))));
  chart->legend()->setAlignment(Qt::AlignRight);

  // Lay the chart out in a scene of the requested size (no window, no view).
  QGraphicsScene scene;
  scene.addItem(chart);  // the scene owns the chart
  chart->setGeometry(QRectF(QPointF(0, 0), QSizeF(size)));
  scene.setSceneRect(QRectF(QPointF(0, 0), QSizeF(size)));
  QCoreApplication::processEvents();  // pending layout requests of the chart
  const QRectF area(QPointF(0, 0), QSizeF(size));
  if (suffix == QLatin1String("png")) {
    QImage image(size, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing);
      scene.render(&painter, area, area);
    }
    if (!image.save(path)) return fail(path + QStringLiteral(": cannot write the PNG file"));
    return true;
  }
  QSvgGenerator svg;
  svg.setFileName(path);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  svg.setTitle(title);
  {
    QPainter painter;
    if (!painter.begin(&svg)) return fail(path + QStringLiteral(": cannot write the SVG file"));
    scene.render(&painter, area, area);
  }
  if (!QFileInfo(path).exists()) return fail(path + QStringLiteral(": cannot write the SVG file"));
  return true;
}

}  // namespace footnav::ui
