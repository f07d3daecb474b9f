#include "app/export/report_pdf.hpp"

#include "nav/eval/metrics.hpp"
#include "nav/param_table.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace footnav::app {
namespace {

class ReportText {
  Q_DECLARE_TR_FUNCTIONS(ReportText)
};

constexpr double kPageW = 210.0, kPageH = 297.0, kMargin = 12.0;  // A4, mm
const QColor kTruth(0x50, 0x50, 0x58);
const QColor kGrid(0xDD, 0xDD, 0xE2);
const QColor kInk(0x20, 0x20, 0x24);
const QColor kMuted(0x6A, 0x6A, 0x72);
const QColor kCheckpoint(0xD6, 0x28, 0x28);

QColor estimatorColor(EstimatorId id) { return QColor::fromRgb(estimatorRgb(id)); }

/// Millimetre layout on a device: every coordinate of this file is in mm.
struct Mm {
  QPointF origin;
  double k = 1.0;  ///< device units per mm
  [[nodiscard]] double operator()(double mm) const { return mm * k; }
  [[nodiscard]] QPointF pt(double x, double y) const { return origin + QPointF(x * k, y * k); }
  [[nodiscard]] QRectF rect(double x, double y, double w, double h) const {
    return {pt(x, y), QSizeF(w * k, h * k)};
  }
};

QFont font(const Mm& mm, double points, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setStyleHint(QFont::SansSerif);
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(points * 25.4 / 72.0 * mm.k))));
  f.setBold(bold);
  return f;
}

QPen pen(const Mm& mm, const QColor& c, double widthMm, Qt::PenStyle style = Qt::SolidLine) {
  QPen p(c, mm(widthMm), style, Qt::RoundCap, Qt::RoundJoin);
  return p;
}

/// 1, 2 or 5 x 10^k closest above `raw`.
double niceStep(double raw) {
  if (!(raw > 0.0)) return 1.0;
  const double e = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * e >= raw) return m * e;
  }
  return 10.0 * e;
}

QString fmt(double v, int decimals = 3) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

const nlohmann::json* find(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* cur = &j;
  for (const char* k : path) {
    if (!cur->is_object() || !cur->contains(k)) return nullptr;
    cur = &(*cur)[k];
  }
  return cur;
}

double num(const nlohmann::json& j, std::initializer_list<const char*> path) {
  const nlohmann::json* v = find(j, path);
  return v && v->is_number() ? v->get<double>() : kNaN;
}

// --- Header ----------------------------------------------------------------

double paintHeader(QPainter& p, const Mm& mm, const WalkExportData& d, const ReportOptions& o) {
  p.setPen(kInk);
  p.setFont(font(mm, 15, true));
  const QString title = o.title.isEmpty() ? ReportText::tr("footnav walk report") : o.title;
  p.drawText(mm.rect(kMargin, kMargin, kPageW - 2 * kMargin, 8), Qt::AlignLeft | Qt::AlignVCenter,
             title);
  p.setFont(font(mm, 7));
  p.setPen(kMuted);
  const QDateTime when = o.generated.isValid() ? o.generated : QDateTime::currentDateTime();
  p.drawText(mm.rect(kMargin, kMargin, kPageW - 2 * kMargin, 8), Qt::AlignRight | Qt::AlignVCenter,
             ReportText::tr("generated %1").arg(when.toString(Qt::ISODate)));
  p.setPen(kInk);
  p.setFont(font(mm, 9, true));
  p.drawText(
      mm.rect(kMargin, kMargin + 9, kPageW - 2 * kMargin, 5), Qt::AlignLeft,
      ReportText::tr("Log: %1").arg(d.logName.isEmpty() ? ReportText::tr("(unnamed)") : d.logName));
  QStringList facts;
  const auto& m = d.metrics;
  if (const double s = num(m, {"log", "samples"}); std::isfinite(s))
    facts << ReportText::tr("%1 samples").arg(static_cast<qint64>(s));
  if (const double s = num(m, {"log", "duration_s"}); std::isfinite(s))
    facts << ReportText::tr("%1 s").arg(fmt(s, 2));
  if (const double s = num(m, {"log", "rate_hz"}); std::isfinite(s))
    facts << ReportText::tr("%1 Hz").arg(fmt(s, 1));
  for (const auto& [k, v] : d.meta) {
    if (k == "footnav log" || k == "rate_hz") continue;
    facts << QStringLiteral("%1: %2").arg(QString::fromStdString(k), QString::fromStdString(v));
  }
  if (const auto* src = find(m, {"alignment", "heading_source"}); src && src->is_string()) {
    facts << ReportText::tr("heading %1° from %2")
                 .arg(fmt(num(m, {"alignment", "heading_deg"}), 1),
                      QString::fromStdString(src->get<std::string>()));
  }
  if (!d.aligned.isEmpty()) facts << ReportText::tr("tracks aligned %1").arg(d.aligned);
  facts << ReportText::tr("parameters: %1").arg(d.configSource);
  p.setFont(font(mm, 7));
  p.setPen(kMuted);
  const QRectF box = mm.rect(kMargin, kMargin + 14.5, kPageW - 2 * kMargin, 7);
  p.drawText(box, Qt::AlignLeft | Qt::TextWordWrap, facts.join(QStringLiteral("  ·  ")));
  return kMargin + 23.0;
}

// --- Track image -----------------------------------------------------------

struct Bounds {
  double x0 = std::numeric_limits<double>::max(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  [[nodiscard]] bool valid() const { return x1 >= x0 && y1 >= y0; }
};

void drawPolyline(QPainter& p, const std::vector<QPointF>& pts, double minStep) {
  if (pts.size() < 2) return;
  QPainterPath path(pts.front());
  QPointF last = pts.front();
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const QPointF d = pts[i] - last;
    if (i + 1 < pts.size() && std::abs(d.x()) + std::abs(d.y()) < minStep) continue;
    path.lineTo(pts[i]);
    last = pts[i];
  }
  p.drawPath(path);
}

void paintTrack(QPainter& p, const Mm& mm, const QRectF& boxMm, const WalkExportData& d,
                const ReportOptions& o) {
  const QRectF box = mm.rect(boxMm.x(), boxMm.y(), boxMm.width(), boxMm.height());
  p.setPen(pen(mm, kGrid, 0.2));
  p.setBrush(Qt::NoBrush);
  p.drawRect(box);
  Bounds b;
  for (const auto& t : d.tracks) {
    for (const auto& r : t.rows) b.add(r.p.x(), r.p.y());
  }
  for (const auto& t : d.truth) b.add(t.p.x(), t.p.y());
  for (const auto& c : d.checkpoints) b.add(c.x, c.y);
  if (!b.valid()) {
    p.setFont(font(mm, 8));
    p.setPen(kMuted);
    p.drawText(box, Qt::AlignCenter, ReportText::tr("No track."));
    return;
  }
  // Equal scale on both axes, 6 % padding, centred.
  const double spanX = std::max(b.x1 - b.x0, 1.0), spanY = std::max(b.y1 - b.y0, 1.0);
  const double inner = 0.88;
  const double s = std::min(box.width() * inner / spanX, box.height() * inner / spanY);
  const double cx = (b.x0 + b.x1) / 2.0, cy = (b.y0 + b.y1) / 2.0;
  const QPointF c = box.center();
  auto map = [&](double x, double y) {
    return QPointF(c.x() + (x - cx) * s, c.y() - (y - cy) * s);
  };
  const QTransform localToDev(s, 0, 0, -s, c.x() - cx * s, c.y() + cy * s);

  p.save();
  p.setClipRect(box);
  if (!o.plan.isNull()) {
    p.save();
    p.setOpacity(0.55);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
    p.setTransform(o.planToLocal * localToDev, true);
    p.drawImage(QPointF(0, 0), o.plan);
    p.restore();
  }
  // Metre grid: a nice step giving about eight lines across the wider axis.
  const double step = niceStep(std::max(box.width(), box.height()) / s / 8.0);
  const double lx0 = cx + (box.left() - c.x()) / s, lx1 = cx + (box.right() - c.x()) / s;
  const double ly0 = cy - (box.bottom() - c.y()) / s, ly1 = cy + (c.y() - box.top()) / s;
  p.setPen(pen(mm, kGrid, 0.12));
  for (double x = std::floor(lx0 / step) * step; x <= lx1; x += step)
    p.drawLine(map(x, ly0), map(x, ly1));
  for (double y = std::floor(ly0 / step) * step; y <= ly1; y += step)
    p.drawLine(map(lx0, y), map(lx1, y));
  const double minStep = mm(0.15);
  if (!d.truth.empty()) {
    std::vector<QPointF> pts;
    for (const auto& t : d.truth) {
      if (t.p.allFinite()) pts.push_back(map(t.p.x(), t.p.y()));
    }
    p.setPen(pen(mm, kTruth, 0.35, Qt::DashLine));
    drawPolyline(p, pts, minStep);
  }
  for (const auto& t : d.tracks) {
    std::vector<QPointF> pts;
    pts.reserve(t.rows.size());
    for (const auto& r : t.rows) {
      if (r.p.allFinite()) pts.push_back(map(r.p.x(), r.p.y()));  // a diverged sample: a gap
    }
    p.setPen(pen(mm, estimatorColor(t.id), 0.4));
    drawPolyline(p, pts, minStep);
  }
  p.setFont(font(mm, 5.5));
  for (std::size_t i = 0; i < d.checkpoints.size(); ++i) {
    const auto& cp = d.checkpoints[i];
    const QPointF q = map(cp.x, cp.y);
    p.setPen(pen(mm, kCheckpoint, 0.3));
    p.setBrush(Qt::white);
    p.drawEllipse(q, mm(0.9), mm(0.9));
    p.setBrush(Qt::NoBrush);
    QString label = cp.label.empty() ? QString::number(i + 1) : QString::fromStdString(cp.label);
    // The distance to the OEKF track, as the window labels the checkpoint.
    if (i < d.checkpointDistM.size() && std::isfinite(d.checkpointDistM[i]))
      label += ReportText::tr(" (%1 m)").arg(d.checkpointDistM[i], 0, 'f', 2);
    p.drawText(q + QPointF(mm(1.2), -mm(1.0)), label);
  }
  p.restore();
  // Scale bar (bottom left) and legend (top left).
  const double barM = niceStep(box.width() / s / 5.0);
  const QPointF b0 = box.bottomLeft() + QPointF(mm(3), -mm(3));
  const QPointF b1 = b0 + QPointF(barM * s, 0);
  p.setPen(pen(mm, kInk, 0.35));
  p.drawLine(b0, b1);
  p.drawLine(b0, b0 - QPointF(0, mm(1)));
  p.drawLine(b1, b1 - QPointF(0, mm(1)));
  p.setFont(font(mm, 6));
  p.drawText(QRectF(b0 - QPointF(0, mm(4.5)), QSizeF(barM * s + mm(20), mm(3.5))),
             Qt::AlignLeft | Qt::AlignBottom,
             ReportText::tr("%1 m  (grid %2 m)").arg(barM).arg(step));
  double ly = box.top() + mm(2.5);
  auto legend = [&](const QColor& col, const QString& text, Qt::PenStyle style) {
    if (style == Qt::NoPen) {  // a marker, as the checkpoints are drawn
      p.setPen(pen(mm, col, 0.3));
      p.setBrush(Qt::white);
      p.drawEllipse(QPointF(box.left() + mm(4.75), ly), mm(0.9), mm(0.9));
      p.setBrush(Qt::NoBrush);
    } else {
      p.setPen(pen(mm, col, 0.5, style));
      p.drawLine(QPointF(box.left() + mm(2.5), ly), QPointF(box.left() + mm(7), ly));
    }
    p.setPen(kInk);
    p.drawText(QRectF(box.left() + mm(8), ly - mm(1.6), mm(30), mm(3.2)),
               Qt::AlignLeft | Qt::AlignVCenter, text);
    ly += mm(3.3);
  };
  for (const auto& t : d.tracks) legend(estimatorColor(t.id), estimatorLabel(t.id), Qt::SolidLine);
  if (!d.truth.empty()) legend(kTruth, ReportText::tr("truth"), Qt::DashLine);
  if (!d.checkpoints.empty()) legend(kCheckpoint, ReportText::tr("checkpoints"), Qt::NoPen);
  // North arrow (local +y), top right.
  const QPointF n0 = box.topRight() + QPointF(-mm(4), mm(8)), n1 = n0 - QPointF(0, mm(5));
  p.setPen(pen(mm, kInk, 0.3));
  p.drawLine(n0, n1);
  p.drawLine(n1, n1 + QPointF(-mm(1), mm(1.5)));
  p.drawLine(n1, n1 + QPointF(mm(1), mm(1.5)));
  p.drawText(QRectF(n1 - QPointF(mm(2), mm(3.5)), QSizeF(mm(4), mm(3))), Qt::AlignCenter,
             QStringLiteral("y"));
}

// --- Table 4 ---------------------------------------------------------------

struct TableRow {
  QString label;
  QString unit;
  std::function<QString(const nlohmann::json&)> cell;  ///< from filters.<name>
};

void paintTable(QPainter& p, const Mm& mm, const QRectF& boxMm, const WalkExportData& d) {
  p.setPen(kInk);
  p.setFont(font(mm, 9, true));
  p.drawText(mm.rect(boxMm.x(), boxMm.y(), boxMm.width(), 5), Qt::AlignLeft | Qt::AlignVCenter,
             ReportText::tr("Comparison of the filters (Table 4)"));
  const nlohmann::json* filters = find(d.metrics, {"filters"});
  std::vector<EstimatorId> ids;
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (filters && filters->contains(estimatorName(id))) ids.push_back(id);
  }
  p.setFont(font(mm, 7));
  if (ids.empty()) {
    p.setPen(kMuted);
    p.drawText(mm.rect(boxMm.x(), boxMm.y() + 7, boxMm.width(), 10), Qt::TextWordWrap,
               ReportText::tr("No metrics for this walk."));
    return;
  }
  auto axisRange = [](const char* axis) {
    return [axis](const nlohmann::json& f) {
      return fmt(num(f, {"error", axis, "min_m"})) + QStringLiteral(" … ") +
             fmt(num(f, {"error", axis, "max_m"}));
    };
  };
  auto value = [](std::initializer_list<const char*> path, int dec) {
    std::vector<const char*> keys(path);
    return [keys, dec](const nlohmann::json& f) {
      const nlohmann::json* cur = &f;
      for (const char* k : keys) {
        if (!cur->is_object() || !cur->contains(k)) return QStringLiteral("–");
        cur = &(*cur)[k];
      }
      return cur->is_number() ? fmt(cur->get<double>(), dec) : QStringLiteral("–");
    };
  };
  std::vector<TableRow> rows;
  const bool truth = find((*filters)[estimatorName(ids.front())], {"error", "east"}) != nullptr;
  const bool cps =
      find((*filters)[estimatorName(ids.front())], {"error", "checkpoints_m"}) != nullptr;
  if (truth) {
    for (const char* axis : {"east", "north"}) {
      const QString a = QString::fromLatin1(axis) == QLatin1String("east")
                            ? ReportText::tr("East")
                            : ReportText::tr("North");
      rows.push_back(
          {ReportText::tr("%1 error range").arg(a), ReportText::tr("m"), axisRange(axis)});
      rows.push_back({ReportText::tr("%1 RMSE").arg(a), ReportText::tr("m"),
                      value({"error", axis, "rmse_m"}, 3)});
      rows.push_back({ReportText::tr("%1 residual rate").arg(a), QStringLiteral("%"),
                      value({"error", axis, "residual_rate_pct"}, 2)});
      rows.push_back({ReportText::tr("%1 confidence").arg(a), QStringLiteral("%"),
                      value({"error", axis, "confidence_pct"}, 2)});
    }
    rows.push_back(
        {ReportText::tr("2D RMSE"), ReportText::tr("m"), value({"error", "rmse_2d_m"}, 3)});
    rows.push_back(
        {ReportText::tr("2D max"), ReportText::tr("m"), value({"error", "max_2d_m"}, 3)});
    rows.push_back({ReportText::tr("CEP50"), ReportText::tr("m"), value({"error", "cep50_m"}, 3)});
    rows.push_back({ReportText::tr("CEP95"), ReportText::tr("m"), value({"error", "cep95_m"}, 3)});
  }
  if (truth || cps) {
    rows.push_back(
        {ReportText::tr("Final error"), ReportText::tr("m"), value({"error", "final_m"}, 3)});
    rows.push_back({ReportText::tr("Final error / distance"), QStringLiteral("%"),
                    value({"error", "final_pct_distance"}, 2)});
  }
  if (cps) {
    rows.push_back(
        {ReportText::tr("Mean to checkpoints"), ReportText::tr("m"), [](const nlohmann::json& f) {
           const auto* a = find(f, {"error", "checkpoints_m"});
           if (!a || !a->is_array() || a->empty()) return QStringLiteral("–");
           double s = 0;
           for (const auto& v : *a) s += v.get<double>();
           return fmt(s / static_cast<double>(a->size()));
         }});
  }
  rows.push_back(
      {ReportText::tr("Distance travelled"), ReportText::tr("m"), value({"distance_m"}, 2)});
  rows.push_back(
      {ReportText::tr("Final position (x, y)"), ReportText::tr("m"), [](const nlohmann::json& f) {
         const auto* a = find(f, {"final"});
         if (!a || !a->is_array() || a->size() < 2) return QStringLiteral("–");
         return fmt((*a)[0].get<double>(), 2) + QStringLiteral(", ") +
                fmt((*a)[1].get<double>(), 2);
       }});
  const double rowH = 4.3, labelW = 31.0, unitW = 6.0;
  const double colW = (boxMm.width() - labelW - unitW) / static_cast<double>(ids.size());
  double y = boxMm.y() + 7.0;
  p.setFont(font(mm, 7, true));
  for (std::size_t i = 0; i < ids.size(); ++i) {
    p.setPen(estimatorColor(ids[i]));
    p.drawText(mm.rect(boxMm.x() + labelW + unitW + colW * static_cast<double>(i), y, colW, rowH),
               Qt::AlignCenter, estimatorLabel(ids[i]));
  }
  y += rowH;
  p.setPen(pen(mm, kInk, 0.25));
  p.drawLine(mm.pt(boxMm.x(), y), mm.pt(boxMm.right(), y));
  p.setFont(font(mm, 6.5));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r % 2 == 1)
      p.fillRect(mm.rect(boxMm.x(), y, boxMm.width(), rowH), QColor(0xF3, 0xF3, 0xF6));
    p.setPen(kInk);
    p.drawText(mm.rect(boxMm.x() + 0.5, y, labelW, rowH), Qt::AlignLeft | Qt::AlignVCenter,
               rows[r].label);
    p.setPen(kMuted);
    p.drawText(mm.rect(boxMm.x() + labelW, y, unitW, rowH), Qt::AlignLeft | Qt::AlignVCenter,
               rows[r].unit);
    p.setPen(kInk);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const QString cell = rows[r].cell((*filters)[estimatorName(ids[i])]);
      p.setFont(font(mm, cell.size() > 11 ? 5.5 : 6.5));  // ranges: two numbers in one cell
      p.drawText(mm.rect(boxMm.x() + labelW + unitW + colW * static_cast<double>(i), y, colW, rowH),
                 Qt::AlignCenter, cell);
      p.setFont(font(mm, 6.5));
    }
    y += rowH;
  }
  p.setPen(pen(mm, kInk, 0.25));
  p.drawLine(mm.pt(boxMm.x(), y), mm.pt(boxMm.right(), y));
  p.setFont(font(mm, 5.5));
  p.setPen(kMuted);
  p.drawText(mm.rect(boxMm.x(), y + 0.8, boxMm.width(), 8), Qt::TextWordWrap,
             truth ? ReportText::tr("Errors are the track minus the truth interpolated at the "
                                    "track's times; residual rate is the normalised RMSE, "
                                    "confidence 100 − residual rate.")
                   : ReportText::tr("No timed truth: errors against the checkpoints where given."));
}

// --- Error curves ----------------------------------------------------------

void paintErrorCurve(QPainter& p, const Mm& mm, const QRectF& boxMm, const WalkExportData& d,
                     int axis) {
  p.setPen(kInk);
  p.setFont(font(mm, 8, true));
  p.drawText(mm.rect(boxMm.x(), boxMm.y(), boxMm.width(), 4.5), Qt::AlignLeft | Qt::AlignVCenter,
             axis == 0 ? ReportText::tr("East error") : ReportText::tr("North error"));
  const QRectF plotMm(boxMm.x() + 9, boxMm.y() + 5.5, boxMm.width() - 10, boxMm.height() - 10);
  const QRectF plot = mm.rect(plotMm.x(), plotMm.y(), plotMm.width(), plotMm.height());
  p.setPen(pen(mm, kGrid, 0.2));
  p.drawRect(plot);
  if (d.truth.size() < 2) {
    p.setFont(font(mm, 7));
    p.setPen(kMuted);
    p.drawText(plot, Qt::AlignCenter, ReportText::tr("No timed reference: no error curve."));
    return;
  }
  const double tFirst = d.truth.front().t, tLast = d.truth.back().t;
  struct Curve {
    EstimatorId id;
    std::vector<std::pair<double, double>> e;
  };
  std::vector<Curve> curves;
  double t0 = std::numeric_limits<double>::max(), t1 = -t0, e0 = 0, e1 = 0;
  for (const auto& t : d.tracks) {
    Curve c{t.id, {}};
    c.e.reserve(t.rows.size());
    for (const auto& r : t.rows) {
      if (r.t < tFirst || r.t > tLast || !r.p.allFinite()) continue;
      const double e = r.p[axis] - eval::interpolate(d.truth, r.t)[axis];
      c.e.emplace_back(r.t, e);
      t0 = std::min(t0, r.t);
      t1 = std::max(t1, r.t);
      e0 = std::min(e0, e);
      e1 = std::max(e1, e);
    }
    curves.push_back(std::move(c));
  }
  if (!(t1 > t0)) return;
  const double span = std::max(e1 - e0, 0.01);
  e0 -= 0.05 * span;
  e1 += 0.05 * span;
  auto map = [&](double t, double e) {
    return QPointF(plot.left() + (t - t0) / (t1 - t0) * plot.width(),
                   plot.bottom() - (e - e0) / (e1 - e0) * plot.height());
  };
  p.setFont(font(mm, 5.5));
  const double eStep = niceStep((e1 - e0) / 5.0);
  for (double e = std::ceil(e0 / eStep) * eStep; e <= e1; e += eStep) {
    p.setPen(pen(mm, std::abs(e) < eStep * 1e-6 ? kMuted : kGrid, 0.12));
    p.drawLine(map(t0, e), map(t1, e));
    p.setPen(kMuted);
    p.drawText(QRectF(plot.left() - mm(9), map(t0, e).y() - mm(1.5), mm(8.5), mm(3)),
               Qt::AlignRight | Qt::AlignVCenter, QString::number(e, 'g', 3));
  }
  const double tStep = niceStep((t1 - t0) / 6.0);
  for (double t = std::ceil(t0 / tStep) * tStep; t <= t1; t += tStep) {
    p.setPen(pen(mm, kGrid, 0.12));
    p.drawLine(map(t, e0), map(t, e1));
    if (map(t, e0).x() > plot.right() - mm(9)) continue;  // leave room for "t (s)"
    p.setPen(kMuted);
    p.drawText(QRectF(map(t, e0).x() - mm(6), plot.bottom() + mm(0.4), mm(12), mm(3)),
               Qt::AlignHCenter | Qt::AlignTop, QString::number(t, 'g', 4));
  }
  p.setPen(kMuted);
  p.drawText(QRectF(plot.right() - mm(20), plot.bottom() + mm(0.4), mm(20), mm(3)),
             Qt::AlignRight | Qt::AlignTop, ReportText::tr("t (s)"));
  p.save();
  p.translate(plot.left() - mm(8.5), plot.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-mm(10), -mm(1.5), mm(20), mm(3)), Qt::AlignCenter, ReportText::tr("m"));
  p.restore();
  p.save();
  p.setClipRect(plot);
  for (const Curve& c : curves) {
    std::vector<QPointF> pts;
    pts.reserve(c.e.size());
    for (const auto& [t, e] : c.e) pts.push_back(map(t, e));
    p.setPen(pen(mm, estimatorColor(c.id), 0.3));
    drawPolyline(p, pts, mm(0.1));
  }
  p.restore();
}

// --- Counters and parameters -----------------------------------------------

double paintCounters(QPainter& p, const Mm& mm, double y, const WalkExportData& d) {
  p.setPen(kInk);
  p.setFont(font(mm, 9, true));
  p.drawText(mm.rect(kMargin, y, 100, 5), Qt::AlignLeft | Qt::AlignVCenter,
             ReportText::tr("Receiver and log"));
  QStringList items;
  const auto& m = d.metrics;
  auto metric = [&](const QString& label, std::initializer_list<const char*> path, int dec) {
    const double v = num(m, path);
    if (std::isfinite(v)) items << QStringLiteral("%1: %2").arg(label, fmt(v, dec));
  };
  metric(ReportText::tr("lost samples"), {"log", "lost_samples"}, 0);
  metric(ReportText::tr("skipped rows"), {"log", "skipped_rows"}, 0);
  metric(ReportText::tr("stance intervals"), {"zupt", "intervals"}, 0);
  metric(ReportText::tr("stationary fraction"), {"zupt", "stationary_fraction"}, 3);
  metric(ReportText::tr("alignment (s)"), {"alignment", "seconds"}, 2);
  metric(ReportText::tr("processing (s)"), {"processing", "seconds"}, 3);
  for (const auto& [k, v] : d.counters) items << QStringLiteral("%1: %2").arg(k).arg(v);
  if (items.isEmpty()) items << ReportText::tr("no counters recorded");
  p.setFont(font(mm, 6.5));
  const int cols = 4;
  const double colW = (kPageW - 2 * kMargin) / cols, rowH = 3.2;
  for (int i = 0; i < items.size(); ++i) {
    const int row = i / cols, col = i % cols;  // grid position: integer division intended
    p.setPen(kInk);
    p.drawText(mm.rect(kMargin + colW * col, y + 5.5 + rowH * row, colW, rowH),
               Qt::AlignLeft | Qt::AlignVCenter, items[i]);
  }
  const int rows = (static_cast<int>(items.size()) + cols - 1) / cols;  // rounded up
  return y + 5.5 + rowH * rows + 2.0;
}

void paintParameters(QPainter& p, const Mm& mm, double y, const WalkExportData& d) {
  p.setPen(kInk);
  p.setFont(font(mm, 9, true));
  p.drawText(mm.rect(kMargin, y, kPageW - 2 * kMargin, 5), Qt::AlignLeft | Qt::AlignVCenter,
             ReportText::tr("Parameters (footnav-config/1, the file footnav-cli --config reads)"));
  // Every row of the parameter table (nav/param_table.hpp): key = value unit.
  QStringList lines;
  for (const Param& prm : paramTable()) {
    const QString unit =
        *prm.unit ? QCoreApplication::translate(kParamTextContext, prm.unit) : QString();
    lines << QStringLiteral("%1 = %2 %3")
                 .arg(QString::fromStdString(prm.key),
                      QString::fromStdString(formatParamValue(prm.get(d.config))), unit)
                 .trimmed();
  }
  const double top = y + 6.0, bottom = kPageH - kMargin;
  // As many columns as needed at a readable size; shrink the font only if
  // even four columns would not fit.
  double points = 6.0;
  int cols = 2;
  double rowH = points * 25.4 / 72.0 * 1.3;
  auto rowsNeeded = [&] { return static_cast<int>((lines.size() + cols - 1) / cols); };
  while (rowsNeeded() * rowH > bottom - top) {
    if (cols < 4) {
      ++cols;
    } else {
      points *= 0.92;
      rowH = points * 25.4 / 72.0 * 1.3;
    }
  }
  const int perCol = static_cast<int>((lines.size() + cols - 1) / cols);
  const double colW = (kPageW - 2 * kMargin) / cols;
  p.setFont(font(mm, points));
  p.setPen(kInk);
  for (int i = 0; i < lines.size(); ++i) {
    const int col = i / perCol, row = i % perCol;  // column-major: integer division intended
    p.drawText(mm.rect(kMargin + colW * col, top + rowH * row, colW - 1, rowH),
               Qt::AlignLeft | Qt::AlignVCenter, lines[i]);
  }
}

}  // namespace

void paintReport(QPainter& p, const QRectF& page, double dotsPerMm, const WalkExportData& data,
                 const ReportOptions& options) {
  const Mm mm{page.topLeft(), dotsPerMm};
  p.save();
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  p.fillRect(page, Qt::white);
  double y = paintHeader(p, mm, data, options);
  const double trackSize = 92.0;
  paintTrack(p, mm, QRectF(kMargin, y, trackSize, trackSize), data, options);
  paintTable(
      p, mm,
      QRectF(kMargin + trackSize + 4.0, y, kPageW - 2 * kMargin - trackSize - 4.0, trackSize),
      data);
  y += trackSize + 3.0;
  const double half = (kPageW - 2 * kMargin - 4.0) / 2.0;
  paintErrorCurve(p, mm, QRectF(kMargin, y, half, 46.0), data, 0);
  paintErrorCurve(p, mm, QRectF(kMargin + half + 4.0, y, half, 46.0), data, 1);
  y += 48.0;
  y = paintCounters(p, mm, y, data);
  paintParameters(p, mm, y, data);
  p.restore();
}

ReportResult writeReportPdf(const QString& path, const WalkExportData& data,
                            const ReportOptions& options) {
  ReportResult res;
  const QString shown = QDir::toNativeSeparators(path);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    res.message = ReportText::tr("Could not write %1: %2.").arg(shown, file.errorString());
    return res;
  }
  {
    QPdfWriter pdf(&file);
    pdf.setResolution(options.resolutionDpi);
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF()));
    pdf.setTitle(options.title.isEmpty()
                     ? ReportText::tr("footnav walk report: %1").arg(data.logName)
                     : options.title);
    pdf.setCreator(QStringLiteral("footnav"));
    QPainter p;
    if (!p.begin(&pdf)) {
      file.cancelWriting();
      res.message = ReportText::tr("Could not start the PDF %1.").arg(shown);
      return res;
    }
    const double dotsPerMm = options.resolutionDpi / 25.4;
    paintReport(p, QRectF(0, 0, kPageW * dotsPerMm, kPageH * dotsPerMm), dotsPerMm, data, options);
    p.end();
  }
  if (!file.commit()) {
    res.message = ReportText::tr("Could not write %1: %2.").arg(shown, file.errorString());
    return res;
  }
  res.ok = true;
  res.message = ReportText::tr("Saved the report %1.").arg(shown);
  return res;
}

}  // namespace footnav::app
