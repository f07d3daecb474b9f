#include "ui/figures/allan_plot.hpp"

#include "ui/figures/figure_plot.hpp"

#include <QColor>
#include <QFileInfo>

#include <algorithm>
#include <cmath>
#include <limits>

namespace footnav::ui {
namespace {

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

void addFittedLines(figures::Panel& panel, const AllanPlotSeries& s, const QColor& color,
                    double& yMin, double& yMax) {
  const analysis::FittedTerm* terms[] = {&s.terms.quantization, &s.terms.whiteNoise,
                                         &s.terms.biasInstability, &s.terms.randomWalk};
  const double tauLo = s.curve.points.front().tau;
  const double tauHi = s.curve.points.back().tau;
  const double ext = std::sqrt(10.0);  // half a decade
  for (int w = 0; w < 4; ++w) {
    const auto& t = *terms[w];
    if (!t.value) continue;
    figures::Series line;
    line.color = color;
    line.dashed = true;
    line.width = 1.5;
    for (double tau : {std::max(tauLo, t.tauFrom / ext), std::min(tauHi, t.tauTo * ext)}) {
      const double v = termAdev(w, *t.value, tau);
      line.points.append(QPointF(tau, v));
      yMin = std::min(yMin, v);
      yMax = std::max(yMax, v);
    }
    panel.series.push_back(std::move(line));
  }
}

}  // namespace

bool renderAllanPlot(const std::vector<AllanPlotSeries>& series, const QString& title,
                     const QString& path, QString* error, QSize size) {
  auto fail = [&](const QString& msg) {
    if (error) *error = msg;
    return false;
  };
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
    return fail(path + QStringLiteral(": the plot file must end in .png or .svg"));
  }
  figures::Panel panel;
  panel.xLabel = QStringLiteral("averaging time tau [s]");
  panel.yLabel = QStringLiteral("Allan deviation [rad/s, m/s^2, uT]");
  panel.logX = true;
  panel.logY = true;
  double xMin = std::numeric_limits<double>::infinity(), xMax = 0.0;
  double yMin = std::numeric_limits<double>::infinity(), yMax = 0.0;
  int idx = 0;
  for (const auto& s : series) {
    if (s.curve.points.empty()) continue;
    const QColor color = seriesColor(idx++);
    figures::Series curve;
    curve.name = s.name;
    curve.color = color;
    curve.markers = true;
    curve.width = 2.0;
    for (const auto& p : s.curve.points) {
      if (!(p.adev > 0.0)) continue;
      curve.points.append(QPointF(p.tau, p.adev));
      xMin = std::min(xMin, p.tau);
      xMax = std::max(xMax, p.tau);
      yMin = std::min(yMin, p.adev);
      yMax = std::max(yMax, p.adev);
    }
    panel.series.push_back(std::move(curve));
    addFittedLines(panel, s, color, yMin, yMax);
  }
  if (idx == 0 || !(xMax > 0.0) || !(yMax > 0.0)) return fail(QStringLiteral("nothing to plot"));
  // Whole decades around the data, so the log axes label cleanly.
  panel.xRange = std::make_pair(std::pow(10.0, std::floor(std::log10(xMin))),
                                std::pow(10.0, std::ceil(std::log10(xMax))));
  panel.yRange = std::make_pair(std::pow(10.0, std::floor(std::log10(yMin))),
                                std::pow(10.0, std::ceil(std::log10(yMax))));
  figures::Figure fig;
  fig.caption = title;
  fig.panels.push_back(std::move(panel));
  return figures::writeFigure(fig, path, suffix, size, error);
}

}  // namespace footnav::ui
