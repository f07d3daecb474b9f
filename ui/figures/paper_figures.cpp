#include "ui/figures/paper_figures.hpp"

#include "nav/analysis/prefilter.hpp"
#include "nav/attitude/alignment.hpp"
#include "nav/attitude/rotation.hpp"
#include "nav/eval/metrics.hpp"
#include "nav/ins/strapdown.hpp"
#include "ui/theme.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QLocale>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextStream>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>

namespace footnav::ui::figures {
namespace {

namespace fa = footnav::analysis;
constexpr double kNaNd = std::numeric_limits<double>::quiet_NaN();
constexpr int kColumns = 1400;  ///< decimation of time series: about a point per pixel
constexpr std::array<EstimatorId, 3> kIds = {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf};

QColor estColor(EstimatorId id) { return theme::estimatorColor(static_cast<std::size_t>(id)); }
QString estLabel(EstimatorId id) { return theme::estimatorLabel(static_cast<std::size_t>(id)); }

QColor light(QColor c) {
  c.setAlpha(110);
  return c;
}

/// One analysed axis of the still recording.
struct StillAxis {
  QString name;
  fa::SensorKind kind;
  int index;
  fa::AllanCurve curve;
  fa::NoiseTerms terms;
};

struct StillResult {
  QString source;
  std::vector<StillAxis> axes;
};

StillResult analyseStill(std::span<const ImuSample> samples, double rateHz, QString source) {
  StillResult r{std::move(source), {}};
  const char* names[] = {"ax", "ay", "az", "gx", "gy", "gz"};
  for (int k = 0; k < 6; ++k) {
    const bool acc = k < 3;
    std::vector<double> y;
    y.reserve(samples.size());
    bool finite = true;
    for (const ImuSample& s : samples) {
      const double v = acc ? s.acc[k] : s.gyr[k - 3];
      finite = finite && std::isfinite(v);
      y.push_back(v);
    }
    const auto ms = fa::logSpacedClusterSizes(y.size(), 10);
    if (!finite || ms.empty()) continue;
    StillAxis a{QString::fromLatin1(names[k]),
                acc ? fa::SensorKind::Accelerometer : fa::SensorKind::Gyroscope,
                k % 3,
                fa::overlappingAllan(y, 1.0 / rateHz, ms),
                {}};
    a.terms = fa::fitNoiseTerms(a.curve);
    r.axes.push_back(std::move(a));
  }
  return r;
}

/// The deviation of one fitted term alone (dashed line of the Allan figures).
double termAdev(const fa::NoiseTerms& all, int which, double tau) {
  fa::NoiseTerms one;
  fa::FittedTerm fa::NoiseTerms::*const members[] = {
      &fa::NoiseTerms::quantization, &fa::NoiseTerms::whiteNoise, &fa::NoiseTerms::biasInstability,
      &fa::NoiseTerms::randomWalk};
  one.*members[which] = all.*members[which];
  return fa::modelAdev(one, tau);
}

Figure allanFigure(const StillResult& still, fa::SensorKind kind) {
  const bool gyro = kind == fa::SensorKind::Gyroscope;
  const double k = gyro ? kRadToDeg * 3600.0 : 1.0;  // rad/s -> deg/h
  Panel panel;
  panel.title = QStringLiteral("Overlapping Allan deviation, fitted IEEE 952 terms dashed");
  panel.xLabel = QStringLiteral("averaging time τ (s)");
  panel.yLabel = gyro ? QStringLiteral("Allan deviation σ(τ) (°/h)")
                      : QStringLiteral("Allan deviation σ(τ) (m/s²)");
  panel.logX = panel.logY = true;
  const QString axisNames[] = {gyro ? QStringLiteral("GyroX") : QStringLiteral("AccX"),
                               gyro ? QStringLiteral("GyroY") : QStringLiteral("AccY"),
                               gyro ? QStringLiteral("GyroZ") : QStringLiteral("AccZ")};
  for (const StillAxis& a : still.axes) {
    if (a.kind != kind || a.curve.points.empty()) continue;
    Series s{axisNames[a.index], theme::axisColor(a.index), {}, false, true, true, 1.8};
    for (const auto& pt : a.curve.points) s.points << QPointF(pt.tau, pt.adev * k);
    panel.series.push_back(std::move(s));
    const fa::FittedTerm* terms[] = {&a.terms.quantization, &a.terms.whiteNoise,
                                     &a.terms.biasInstability, &a.terms.randomWalk};
    const double lo = a.curve.points.front().tau, hi = a.curve.points.back().tau;
    for (int w = 0; w < 4; ++w) {
      if (!terms[w]->value) continue;
      const double t0 = std::max(lo, terms[w]->tauFrom / std::sqrt(10.0));
      const double t1 = std::min(hi, terms[w]->tauTo * std::sqrt(10.0));
      Series line{{}, theme::axisColor(a.index), {}, true, false, true, 1.2};
      for (double tau : {t0, t1}) line.points << QPointF(tau, termAdev(a.terms, w, tau) * k);
      panel.series.push_back(std::move(line));
    }
  }
  Figure f;
  f.number = gyro ? QStringLiteral("Figure 9") : QStringLiteral("Figure 8");
  f.caption = gyro ? QStringLiteral("Analysis of the gyroscope with variance")
                   : QStringLiteral("Analysis of the accelerometer with variance");
  f.source = still.source;
  f.panels.push_back(std::move(panel));
  return f;
}

/// Tables 2 and 3 in the paper's row order (then any further term footnav fits).
PaperTable noiseTable(const StillResult& still, fa::SensorKind kind) {
  const bool gyro = kind == fa::SensorKind::Gyroscope;
  const std::vector<std::string> order =
      gyro ? std::vector<std::string>{"angle_random_walk_deg_per_sqrt_h",
                                      "bias_instability_deg_per_h", "quantization_urad",
                                      "rate_random_walk_deg_per_h_per_sqrt_h"}
           : std::vector<std::string>{
                 "acceleration_random_walk_m_per_s_per_h_1_5", "bias_instability_m_per_s_per_h",
                 "velocity_random_walk_m_per_s_per_sqrt_h", "quantization_m_per_s"};
  const QStringList cols =
      gyro ? QStringList{"GyroX", "GyroY", "GyroZ"} : QStringList{"AccX", "AccY", "AccZ"};
  const QStringList keys = gyro ? QStringList{"gx", "gy", "gz"} : QStringList{"ax", "ay", "az"};
  PaperTable t;
  t.number = gyro ? QStringLiteral("Table 3") : QStringLiteral("Table 2");
  t.caption = gyro ? QStringLiteral("Analysis of the gyroscope with wavelet variance")
                   : QStringLiteral("Analysis of the accelerometer with wavelet variance");
  t.fileStem = gyro ? QStringLiteral("table3") : QStringLiteral("table2");
  t.header = QStringList{QStringLiteral("Error item"), QStringLiteral("Unit")} + cols;
  t.csv.push_back(QStringList{"key", "error_item", "unit"} + keys);
  for (const std::string& key : order) {
    QStringList row, csv;
    std::array<const StillAxis*, 3> axes{};
    for (const StillAxis& a : still.axes) {
      if (a.kind == kind) axes[static_cast<std::size_t>(a.index)] = &a;
    }
    fa::ReportRow proto;
    bool found = false;
    std::array<std::optional<double>, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) {
      if (!axes[i]) continue;
      for (const auto& r : fa::reportRows(kind, axes[i]->terms)) {
        if (r.key != key) continue;
        proto = r;
        found = true;
        v[i] = r.value;
      }
    }
    if (!found) continue;
    QString label = QString::fromStdString(proto.label);
    label[0] = label[0].toUpper();
    row << label << QString::fromStdString(proto.unit);
    csv << QString::fromStdString(key) << QString::fromStdString(proto.label)
        << QString::fromStdString(proto.unit);
    for (std::size_t i = 0; i < 3; ++i) {
      row << (v[i] ? QString::number(*v[i], 'g', 5) : QStringLiteral("unresolved"));
      csv << (v[i] ? QString::number(*v[i], 'g', QLocale::FloatingPointShortest) : QString());
    }
    t.rows.push_back(row);
    t.csv.push_back(csv);
  }
  return t;
}

PaperTable table4(const nlohmann::json& metrics) {
  PaperTable t;
  t.number = QStringLiteral("Table 4");
  t.caption = QStringLiteral("Comparison of error in different trajectory positions");
  t.fileStem = QStringLiteral("table4");
  t.header = QStringList{QStringLiteral("")};
  QStringList csvHead{"metric"};
  std::vector<const nlohmann::json*> axes;
  for (EstimatorId id : kIds) {
    const auto& f = metrics["filters"];
    if (!f.contains(estimatorName(id)) || !f[estimatorName(id)].contains("error")) continue;
    const auto& e = f[estimatorName(id)]["error"];
    if (!e.contains("east")) continue;
    for (const char* ax : {"east", "north"}) {
      t.header << estLabel(id) + QStringLiteral(" ") + (ax[0] == 'e' ? "East" : "North");
      csvHead << QString::fromLatin1(estimatorName(id)) + "_" + ax;
      axes.push_back(&e[ax]);
    }
  }
  t.csv.push_back(csvHead);
  struct Row {
    const char* key;
    const char* label;
  };
  const Row rows[] = {{"min_m", "Error, lowest (m)"},
                      {"max_m", "Error, highest (m)"},
                      {"rmse_m", "Root mean square error (m)"},
                      {"residual_rate_pct", "Residual rate (%)"},
                      {"confidence_pct", "Confidence (%)"}};
  QStringList range{QStringLiteral("Range of error (m)")};
  for (const auto* a : axes) {
    range << QStringLiteral("%1 to %2")
                 .arg((*a)["min_m"].get<double>(), 0, 'f', 4)
                 .arg((*a)["max_m"].get<double>(), 0, 'f', 4);
  }
  t.rows.push_back(range);
  for (const Row& r : rows) {
    QStringList csv{QString::fromLatin1(r.key)};
    for (const auto* a : axes)
      csv << QString::number((*a)[r.key].get<double>(), 'g', QLocale::FloatingPointShortest);
    t.csv.push_back(csv);
    if (r.key[0] == 'm') continue;  // min and max: the "Range of error" row
    QStringList row{QString::fromLatin1(r.label)};
    for (const auto* a : axes) row << QString::number((*a)[r.key].get<double>(), 'f', 4);
    t.rows.push_back(row);
  }
  return t;
}

/// Breaks a wrapped angle's line where it jumps by more than 180 degrees.
void appendAngle(QList<QPointF>& pts, double t, double deg) {
  if (!pts.isEmpty() && std::isfinite(pts.back().y()) && std::abs(deg - pts.back().y()) > 180.0) {
    pts << QPointF(t, kNaNd);
  }
  pts << QPointF(t, deg);
}

Panel timePanel(QString title, QString yLabel) {
  Panel p;
  p.title = std::move(title);
  p.xLabel = QStringLiteral("time (s)");
  p.yLabel = std::move(yLabel);
  return p;
}

void addBands(Panel& p, const app::RunCollector& run, double t0, double t1) {
  for (const auto& [a, b] : run.zupt()) {
    if (b >= t0 && a <= t1) p.bands.emplace_back(std::max(a, t0), std::min(b, t1));
  }
  p.bandLabel = QStringLiteral("stance (ZUPT)");
}

struct WalkContext {
  const PaperInputs* in;
  const app::RunCollector* run;
  QString source;  ///< "walk.csv, 100 Hz, 45.2 s"
  double t0 = 0.0, t1 = 0.0;
};

Figure denoiseFigure(const WalkContext& c, const std::vector<ImuSample>& dn, double a, double b) {
  const auto& raw = c.in->walk.samples;
  const PrefilterConfig& pf = c.in->setup.config.prefilter;
  Figure f;
  f.number = QStringLiteral("Figure 10");
  f.caption = QStringLiteral("Accelerometer signal before and after wavelet denoising");
  f.source = c.source + QStringLiteral("; %1, %2, %3 threshold, level %4, %5 scaling; t %6-%7 s")
                            .arg(QString::fromStdString(pf.wavelet))
                            .arg(QString::fromStdString(pf.threshold))
                            .arg(pf.soft ? "soft" : "hard")
                            .arg(pf.level)
                            .arg(QString::fromStdString(pf.scaling))
                            .arg(a, 0, 'f', 1)
                            .arg(b, 0, 'f', 1);
  f.columns = 2;
  const char* names[] = {"x", "y", "z"};
  Panel removed = timePanel(QStringLiteral("Removed by the denoising (raw − denoised)"),
                            QStringLiteral("acceleration (m/s²)"));
  for (int k = 0; k < 3; ++k) {
    Panel p = timePanel(QStringLiteral("Acceleration %1").arg(names[k]),
                        QStringLiteral("acceleration (m/s²)"));
    Series sr{QStringLiteral("raw"), light(theme::axisColor(k)), {}, false, false, true, 1.2};
    Series sd{
        QStringLiteral("denoised"), theme::axisColor(k).darker(130), {}, false, false, true, 1.6};
    Series sx{QStringLiteral("%1").arg(names[k]), theme::axisColor(k), {}, false, false, true, 1.0};
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i].t < a || raw[i].t > b) continue;
      sr.points << QPointF(raw[i].t, raw[i].acc[k]);
      sd.points << QPointF(raw[i].t, dn[i].acc[k]);
      sx.points << QPointF(raw[i].t, raw[i].acc[k] - dn[i].acc[k]);
    }
    sr.points = decimate(sr.points, kColumns / 2);
    sd.points = decimate(sd.points, kColumns / 2);
    sx.points = decimate(sx.points, kColumns / 2);
    p.series = {sr, sd};
    removed.series.push_back(sx);
    f.panels.push_back(std::move(p));
  }
  f.panels.push_back(std::move(removed));
  return f;
}

Figure waveletFigure(const WalkContext& c, const std::vector<ImuSample>& dn) {
  const auto& raw = c.in->walk.samples;
  Figure f;
  f.number = QStringLiteral("Figure 11");
  f.caption = QStringLiteral("Wavelet variance of the accelerometer before and after denoising");
  f.source =
      c.source + QStringLiteral(
                     "; Haar wavelet variance (eq. 1) of the raw signal, the denoised signal and "
                     "the part the denoising removed");
  Panel p;
  p.title = QStringLiteral("Haar wavelet variance ν²(τ) per axis");
  p.xLabel = QStringLiteral("scale τ (s)");
  p.yLabel = QStringLiteral("wavelet variance ν²(τ) ((m/s²)²)");
  p.logX = p.logY = true;
  const double tau0 = 1.0 / c.in->walk.rateHz;
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    std::vector<double> yr, yd, yx;
    yr.reserve(raw.size());
    yd.reserve(raw.size());
    yx.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      yr.push_back(raw[i].acc[k]);
      yd.push_back(dn[i].acc[k]);
      yx.push_back(raw[i].acc[k] - dn[i].acc[k]);
    }
    const QColor col = theme::axisColor(k);
    Series sr{QStringLiteral("%1 raw").arg(names[k]), col, {}, false, true, true, 1.6};
    Series sd{
        QStringLiteral("%1 denoised").arg(names[k]), col.darker(140), {}, true, false, true, 1.4};
    Series sx{QStringLiteral("%1 removed").arg(names[k]), light(col), {}, false, true, true, 1.4};
    for (const auto& pt : fa::haarWaveletVariance(yr, tau0))
      sr.points << QPointF(pt.tau, pt.variance);
    for (const auto& pt : fa::haarWaveletVariance(yd, tau0))
      sd.points << QPointF(pt.tau, pt.variance);
    for (const auto& pt : fa::haarWaveletVariance(yx, tau0))
      sx.points << QPointF(pt.tau, pt.variance);
    p.series.push_back(std::move(sr));
    p.series.push_back(std::move(sd));
    p.series.push_back(std::move(sx));
  }
  f.panels.push_back(std::move(p));
  return f;
}

Figure titled(const char* number, const char* caption, const QString& source) {
  Figure f;
  f.number = QString::fromLatin1(number);
  f.caption = QString::fromLatin1(caption);
  f.source = source;
  return f;
}

Figure attitudeFigure(const WalkContext& c) {
  const auto& raw = c.in->walk.samples;
  const auto& epochs = c.run->epochs();
  Figure f =
      titled("Figure 12", "Raw attitude measurement against the attitude fusion output", c.source);
  const QString names[] = {QStringLiteral("roll"), QStringLiteral("pitch"), QStringLiteral("yaw")};
  Panel a = timePanel(QStringLiteral("(a) The initial attitude measurement (accelerometer tilt, "
                                     "tilt-compensated magnetometer heading)"),
                      QStringLiteral("angle (°)"));
  Panel b = timePanel(QStringLiteral("(b) The output of the attitude fusion filter"),
                      QStringLiteral("angle (°)"));
  std::array<QList<QPointF>, 3> pa, pb;
  bool anyMag = false;
  for (const ImuSample& s : raw) {
    if (s.t < c.t0) continue;
    const Vec3 rpy = measuredRollPitchYawDeg(s, c.in->setup.config.alignment);
    pa[0] << QPointF(s.t, rpy.x());
    pa[1] << QPointF(s.t, rpy.y());
    if (s.hasMag()) {
      anyMag = true;
      appendAngle(pa[2], s.t, rpy.z());
    } else if (!pa[2].isEmpty()) {
      pa[2] << QPointF(s.t, kNaNd);
    }
  }
  for (const app::EpochRec& e : epochs) {
    pb[0] << QPointF(e.t, e.fusionRpyDeg[0]);
    pb[1] << QPointF(e.t, e.fusionRpyDeg[1]);
    appendAngle(pb[2], e.t, e.fusionRpyDeg[2]);
  }
  for (int k = 0; k < 3; ++k) {
    if (k < 2 || anyMag) {
      a.series.push_back(
          {names[k], theme::axisColor(k), decimate(pa[k], kColumns), false, false, true, 1.2});
    }
    b.series.push_back(
        {names[k], theme::axisColor(k), decimate(pb[k], kColumns), false, false, true, 1.4});
  }
  if (!anyMag) a.note = QStringLiteral("no raw heading: the log has no magnetometer");
  // The same scale on both panels, so the noise shows against the same range.
  double lo = -180.0, hi = 180.0;
  if (!anyMag) {
    lo = 1e9;
    hi = -1e9;
    for (const Panel* p : {&a, &b}) {
      for (const Series& s : p->series) {
        for (const QPointF& pt : s.points) {
          if (!std::isfinite(pt.y())) continue;
          lo = std::min(lo, pt.y());
          hi = std::max(hi, pt.y());
        }
      }
    }
    const double pad = std::max(1.0, (hi - lo) * 0.05);
    lo -= pad;
    hi += pad;
  }
  a.yRange = b.yRange = std::make_pair(lo, hi);
  a.xRange = b.xRange = std::make_pair(c.t0, c.t1);
  f.panels = {std::move(a), std::move(b)};
  return f;
}

Figure zuptFigure(const WalkContext& c) {
  const auto& raw = c.in->walk.samples;
  const DetectorConfig& d = c.in->setup.config.detector;
  Figure f;
  f.number = QStringLiteral("Figure 13");
  f.caption = QStringLiteral("Zero-velocity intervals on the sensor outputs");
  f.source = c.source + QStringLiteral("; shaded: the detector's stance decision (%1 intervals)")
                            .arg(c.run->zupt().size());
  Panel pa = timePanel(QStringLiteral("Accelerometer |f|"), QStringLiteral("|f| (m/s²)"));
  Panel pg = timePanel(QStringLiteral("Gyroscope |ω|"), QStringLiteral("|ω| (rad/s)"));
  Panel pm = timePanel(QStringLiteral("Magnetometer |m|"), QStringLiteral("|m| (µT)"));
  QList<QPointF> la, lg, lm;
  for (const ImuSample& s : raw) {
    la << QPointF(s.t, s.acc.norm());
    lg << QPointF(s.t, s.gyr.norm());
    lm << QPointF(s.t, s.hasMag() ? s.mag.norm() : kNaNd);
  }
  const QColor th = theme::thresholdColor();
  pa.series.push_back({QStringLiteral("|f|"), theme::axisColor(2), decimate(la, kColumns), false,
                       false, true, 1.2});
  pg.series.push_back({QStringLiteral("|ω|"), theme::axisColor(2), decimate(lg, kColumns), false,
                       false, true, 1.2});
  pm.series.push_back({QStringLiteral("|m|"), theme::axisColor(2), decimate(lm, kColumns), false,
                       false, true, 1.2});
  if (d.type == DetectorType::MultiCondition) {
    pa.hlines = {{d.accMin, th, QStringLiteral("T a,min %1").arg(d.accMin)},
                 {d.accMax, th, QStringLiteral("T a,max %1").arg(d.accMax)}};
    pg.hlines = {{d.gyroMax, th, QStringLiteral("T ω %1").arg(d.gyroMax)}};
  }
  for (Panel* p : {&pa, &pg, &pm}) {
    addBands(*p, *c.run, c.t0, c.t1);
    p->xRange = std::make_pair(c.t0, c.t1);
  }
  f.panels = {std::move(pa), std::move(pg)};
  if (c.in->walk.hasMag) f.panels.push_back(std::move(pm));
  return f;
}

Figure velocityFigure(const WalkContext& c) {
  const auto& raw = c.in->walk.samples;
  const auto& epochs = c.run->epochs();
  Figure f =
      titled("Figure 14", "Velocity without and with the zero-velocity correction", c.source);
  const QString comp[] = {QStringLiteral("east"), QStringLiteral("north"), QStringLiteral("up")};
  Panel a = timePanel(
      QStringLiteral("(a) Without correction: strapdown with the fusion attitude, no ZUPT"),
      QStringLiteral("velocity (m/s)"));
  Panel b = timePanel(QStringLiteral("(b) With the ZUPT correction: OEKF"),
                      QStringLiteral("velocity (m/s)"));
  Panel s =
      timePanel(QStringLiteral("(c) Speed of INS, KF and OEKF"), QStringLiteral("speed (m/s)"));
  // (a): integrate the raw specific force with the fusion attitude from the end of the
  // alignment, never reset: what the zero-velocity updates take away.
  std::array<QList<QPointF>, 3> va;
  Vec3 p = Vec3::Zero(), v = Vec3::Zero();
  std::size_t j = 0;
  double last = kNaNd;
  for (const app::EpochRec& e : epochs) {
    while (j < raw.size() && raw[j].t < e.t) ++j;
    if (j >= raw.size()) break;
    if (std::isfinite(last)) {
      const double dt = std::clamp(e.t - last, 0.0, c.in->setup.config.maxStepSeconds);
      const Quat q = fromRollPitchYaw(e.fusionRpyDeg[0] * kDegToRad, e.fusionRpyDeg[1] * kDegToRad,
                                      e.fusionRpyDeg[2] * kDegToRad);
      integrateVelocityPosition(p, v, q * raw[j].acc, dt, c.in->setup.config.gravity);
    }
    last = e.t;
    for (int k = 0; k < 3; ++k) va[static_cast<std::size_t>(k)] << QPointF(e.t, v[k]);
  }
  std::array<QList<QPointF>, 3> vb;
  for (const io::TrackRow& r : c.run->rows(EstimatorId::Oekf)) {
    for (int k = 0; k < 3; ++k) vb[static_cast<std::size_t>(k)] << QPointF(r.t, r.v[k]);
  }
  for (int k = 0; k < 3; ++k) {
    a.series.push_back({comp[k], theme::axisColor(k),
                        decimate(va[static_cast<std::size_t>(k)], kColumns), false, false, true,
                        1.3});
    b.series.push_back({comp[k], theme::axisColor(k),
                        decimate(vb[static_cast<std::size_t>(k)], kColumns), false, false, true,
                        1.3});
  }
  for (EstimatorId id : kIds) {
    QList<QPointF> sp;
    for (const io::TrackRow& r : c.run->rows(id)) sp << QPointF(r.t, r.v.head<2>().norm());
    if (!sp.isEmpty())
      s.series.push_back(
          {estLabel(id), estColor(id), decimate(sp, kColumns), false, false, true, 1.3});
  }
  for (Panel* x : {&a, &b, &s}) {
    addBands(*x, *c.run, c.t0, c.t1);
    x->xRange = std::make_pair(c.t0, c.t1);
  }
  f.panels = {std::move(a), std::move(b), std::move(s)};
  return f;
}

Figure trackFigure(const WalkContext& c) {
  Figure f;
  f.number = QStringLiteral("Figure 15");
  f.caption = QStringLiteral("Positioning with INS, KF and OEKF");
  f.source = c.source;
  Panel p;
  p.title = QStringLiteral("Track in the local east-north plane");
  p.xLabel = QStringLiteral("east (m)");
  p.yLabel = QStringLiteral("north (m)");
  p.equalAspect = true;
  const auto& truth = c.in->setup.truth;
  auto thin = [](const QList<QPointF>& pts) {
    const qsizetype step = std::max<qsizetype>(1, pts.size() / 6000);
    if (step == 1) return pts;
    QList<QPointF> out;
    for (qsizetype i = 0; i < pts.size(); i += step) out << pts[i];
    out << pts.back();
    return out;
  };
  if (!truth.empty()) {
    QList<QPointF> t;
    for (const TruthPoint& tp : truth) t << QPointF(tp.p.x(), tp.p.y());
    p.series.push_back(
        {QStringLiteral("truth"), theme::truthColor(), thin(t), true, false, true, 1.6});
  }
  QPointF start, end;
  for (EstimatorId id : kIds) {
    QList<QPointF> pts;
    for (const io::TrackRow& r : c.run->rows(id)) pts << QPointF(r.p.x(), r.p.y());
    if (pts.isEmpty()) continue;
    start = pts.front();
    end = pts.back();
    p.series.push_back({estLabel(id), estColor(id), thin(pts), false, false, true, 1.6});
  }
  p.series.push_back(
      {QStringLiteral("start"), QColor(0xD6, 0x28, 0x28), {start}, false, true, false, 1.0});
  p.series.push_back(
      {QStringLiteral("end (OEKF)"), QColor(0x1F, 0x4E, 0xD8), {end}, false, true, false, 1.0});
  f.panels.push_back(std::move(p));
  return f;
}

Figure errorFigure(const WalkContext& c, int axis) {
  Figure f;
  f.number = axis == 0 ? QStringLiteral("Figure 16") : QStringLiteral("Figure 17");
  f.caption = axis == 0 ? QStringLiteral("Position error in the east direction")
                        : QStringLiteral("Position error in the north direction");
  f.source = c.source + QStringLiteral("; estimate minus the truth at the same time");
  Panel p =
      timePanel(axis == 0 ? QStringLiteral("East error") : QStringLiteral("North error"),
                axis == 0 ? QStringLiteral("east error (m)") : QStringLiteral("north error (m)"));
  const auto& truth = c.in->setup.truth;
  for (EstimatorId id : kIds) {
    QList<QPointF> pts;
    std::size_t hint = 0;
    for (const io::TrackRow& r : c.run->rows(id)) {
      if (r.t < truth.front().t || r.t > truth.back().t) continue;
      pts << QPointF(r.t, r.p[axis] - eval::interpolate(truth, r.t, hint)[axis]);
    }
    if (!pts.isEmpty())
      p.series.push_back(
          {estLabel(id), estColor(id), decimate(pts, kColumns), false, false, true, 1.3});
  }
  p.hlines = {{0.0, theme::truthColor(), {}}};
  p.xRange = std::make_pair(c.t0, c.t1);
  f.panels.push_back(std::move(p));
  return f;
}

QString describe(const QString& name, const io::WalkLog& log) {
  const double dur = log.samples.empty() ? 0.0 : log.samples.back().t - log.samples.front().t;
  return QStringLiteral("%1, %2 Hz, %3 s").arg(name).arg(log.rateHz, 0, 'g', 4).arg(dur, 0, 'f', 1);
}

}  // namespace

Vec3 measuredRollPitchYawDeg(const ImuSample& s, const AlignmentConfig& cfg) {
  Vec3 rpy = rollPitchYaw(alignStill({s}, cfg, std::nullopt).q) * kRadToDeg;
  if (!s.hasMag()) rpy.z() = kNaNd;
  return rpy;
}

PaperInputs paperInputsFromWalk(const app::Walk& walk) {
  PaperInputs in;
  in.walkName = walk.name();
  const std::size_t n = walk.samples.size();
  in.walk.samples.reserve(n);
  for (std::size_t i = 0; i < n; ++i) in.walk.samples.push_back(app::toSample(walk.samples[i]));
  in.walk.rateHz = walk.rateHz;
  in.walk.hasMag = walk.hasMag;
  in.walk.meta = walk.meta;
  if (const auto run = walk.run()) in.setup.config = run->config();
  if (walk.truthPeriod <= 0.0) in.setup.truth = walk.truth;
  in.setup.checkpoints = walk.checkpoints;
  in.setup.headingDeg = walk.start.headingDeg;
  in.setup.logName = walk.name().toStdString();
  return in;
}

PaperFigures buildPaperFigures(const PaperInputs& in) {
  PaperFigures out;
  const io::WalkLog& walk = in.walk;
  if (walk.samples.empty()) throw std::invalid_argument("the walk holds no samples");
  app::RunStats stats;
  app::RunCollector run = app::runLog(walk, in.setup, stats, true);
  const bool aligned = stats.headingAligned;
  out.metrics = app::metricsJson(run, in.setup, stats);
  WalkContext c{&in, &run, describe(in.walkName, walk), walk.samples.front().t,
                walk.samples.back().t};
  if (aligned)
    c.source += QStringLiteral("; tracks turned onto the truth's first metre (heading@1m)");

  // A still recording given as the walk: no step, (almost) all stance.
  const bool still = run.zupt().size() <= 1 && run.stationaryFraction() > 0.9;

  // Figures 8-9, Tables 2-3.
  std::optional<StillResult> sr;
  if (in.still) {
    sr = analyseStill(in.still->samples, in.still->rateHz, describe(in.stillName, *in.still));
    out.notes << QStringLiteral("Figures 8-9 and Tables 2-3 from the still recording %1.")
                     .arg(in.stillName);
  } else if (still) {
    sr = analyseStill(walk.samples, walk.rateHz,
                      describe(in.walkName, walk) + QStringLiteral(" (at rest)"));
    out.notes << QStringLiteral("Figures 8-9 and Tables 2-3 from %1, a recording at rest.")
                     .arg(in.walkName);
  } else {
    // The walk's still start, when long enough, stands in for a still recording.
    double len = 0.0;
    if (!run.zupt().empty() && run.zupt().front().first <= c.t0 + 2.0) {
      len = run.zupt().front().second - run.zupt().front().first;
    }
    if (len >= in.minStillStartS) {
      const double a = run.zupt().front().first + 0.5, b = run.zupt().front().second - 0.5;
      std::vector<ImuSample> s;
      for (const ImuSample& x : walk.samples) {
        if (x.t >= a && x.t <= b) s.push_back(x);
      }
      sr = analyseStill(s, walk.rateHz,
                        QStringLiteral("the still start of %1 (%2 s at %3 Hz)")
                            .arg(in.walkName)
                            .arg(b - a, 0, 'f', 0)
                            .arg(walk.rateHz, 0, 'g', 4));
      out.notes << QStringLiteral("Figures 8-9 and Tables 2-3 from the walk's still start (%1 s).")
                       .arg(b - a, 0, 'f', 0);
    } else {
      out.notMade << QStringLiteral(
                         "Figures 8-9, Tables 2-3 (sensor error analysis): no still recording "
                         "(--still) was given and the walk's still start is %1 s, shorter than "
                         "the %2 s the Allan deviation needs to reach its long-term terms.")
                         .arg(len, 0, 'f', 1)
                         .arg(in.minStillStartS, 0, 'f', 0);
    }
  }
  if (sr) {
    bool acc = false, gyr = false;
    for (const StillAxis& a : sr->axes) {
      acc = acc || a.kind == fa::SensorKind::Accelerometer;
      gyr = gyr || a.kind == fa::SensorKind::Gyroscope;
    }
    if (acc)
      out.figures.emplace_back(QStringLiteral("fig08"),
                               allanFigure(*sr, fa::SensorKind::Accelerometer));
    if (gyr)
      out.figures.emplace_back(QStringLiteral("fig09"),
                               allanFigure(*sr, fa::SensorKind::Gyroscope));
    if (acc) out.tables.push_back(noiseTable(*sr, fa::SensorKind::Accelerometer));
    if (gyr) out.tables.push_back(noiseTable(*sr, fa::SensorKind::Gyroscope));
    if (!acc || !gyr) {
      out.notMade << QStringLiteral(
          "Figures 8-9, Tables 2-3: the still recording is too short or "
          "has non-finite readings on some axes (at least 5 samples).");
    }
  }

  // Figures 10-11: the prefilter's own settings (PipelineConfig::prefilter).
  std::vector<ImuSample> dn = walk.samples;
  try {
    analysis::denoiseSamples(dn, in.setup.config.prefilter);
    double a = c.t0, b = c.t1;
    if (b - a > 20.0) {
      // An 8 s excerpt from a second before the first step: the gait, readable.
      a = run.zupt().empty() ? c.t0 : std::max(c.t0, run.zupt().front().second - 1.0);
      b = std::min(c.t1, a + 8.0);
    }
    out.figures.emplace_back(QStringLiteral("fig10"), denoiseFigure(c, dn, a, b));
    out.figures.emplace_back(QStringLiteral("fig11"), waveletFigure(c, dn));
  } catch (const std::exception& e) {
    out.notMade
        << QStringLiteral("Figures 10-11 (wavelet denoising): %1").arg(QString::fromUtf8(e.what()));
  }

  out.figures.emplace_back(QStringLiteral("fig12"), attitudeFigure(c));
  if (!walk.hasMag) {
    out.notMade << QStringLiteral(
        "Figure 12a, raw heading: the log has no magnetometer, so only "
        "the raw roll and pitch (accelerometer tilt) are drawn.");
    out.notMade << QStringLiteral("Figure 13, magnetometer panel: the log has no magnetometer.");
  }
  out.figures.emplace_back(QStringLiteral("fig13"), zuptFigure(c));
  if (still) {
    out.notMade << QStringLiteral(
                       "Figures 14-17, Table 4 (velocity, tracks, errors): the log "
                       "holds no steps (%1 stance interval, %2 % stance): it is a "
                       "recording at rest.")
                       .arg(run.zupt().size())
                       .arg(run.stationaryFraction() * 100.0, 0, 'f', 0);
    return out;
  }
  out.figures.emplace_back(QStringLiteral("fig14"), velocityFigure(c));
  out.figures.emplace_back(QStringLiteral("fig15"), trackFigure(c));
  if (in.setup.truth.empty()) {
    out.notMade << QStringLiteral(
        "Figures 16-17 and Table 4 (east and north errors): no truth "
        "(--truth) was given, so there is nothing to measure the "
        "tracks against.");
  } else {
    out.figures.emplace_back(QStringLiteral("fig16"), errorFigure(c, 0));
    out.figures.emplace_back(QStringLiteral("fig17"), errorFigure(c, 1));
    out.tables.push_back(table4(out.metrics));
  }
  return out;
}

namespace {

QString csvText(const PaperTable& t) {
  QString s;
  for (const QStringList& row : t.csv) {
    QStringList cells;
    for (QString cell : row) {
      if (cell.contains(',') || cell.contains('"')) cell = '"' + cell.replace('"', "\"\"") + '"';
      cells << cell;
    }
    s += cells.join(',') + '\n';
  }
  return s;
}

bool writeText(const QString& path, const QString& text, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Text)) {
    *error = path + QStringLiteral(": ") + f.errorString();
    return false;
  }
  f.write(text.toUtf8());
  if (!f.commit()) {
    *error = path + QStringLiteral(": ") + f.errorString();
    return false;
  }
  return true;
}

QFont pageFont(double px, bool bold = false) {
  QFont f(QStringLiteral("DejaVu Sans"));
  f.setPixelSize(std::max(1, static_cast<int>(std::lround(px))));
  f.setBold(bold);
  return f;
}

/// A table page: the caption and a ruled grid (PDF).
void paintTable(QPainter& p, const QRectF& page, const PaperTable& t, double sc) {
  p.fillRect(page, Qt::white);
  p.setPen(QColor(0x20, 0x20, 0x24));
  p.setFont(pageFont(19 * sc, true));
  p.drawText(QRectF(page.left() + 14 * sc, page.top() + 6 * sc, page.width(), 28 * sc),
             Qt::AlignLeft | Qt::AlignVCenter, t.number + QStringLiteral(". ") + t.caption);
  const int cols = static_cast<int>(t.header.size());
  const double x0 = page.left() + 30 * sc, w = page.width() - 60 * sc;
  const double first = w * (cols > 5 ? 0.26 : 0.34);
  const double rest = (w - first) / std::max(1, cols - 1);
  double y = page.top() + 60 * sc;
  const double row = 34 * sc;
  auto line = [&](double yy, double width) {
    p.setPen(QPen(QColor(0x60, 0x60, 0x68), width * sc));
    p.drawLine(QPointF(x0, yy), QPointF(x0 + w, yy));
  };
  auto cells = [&](const QStringList& r, bool bold) {
    p.setFont(pageFont(13.5 * sc, bold));
    p.setPen(QColor(0x20, 0x20, 0x24));
    for (int i = 0; i < r.size() && i < cols; ++i) {
      const double x = i == 0 ? x0 : x0 + first + (i - 1) * rest;
      const double cw = i == 0 ? first : rest;
      p.drawText(QRectF(x + 4 * sc, y, cw - 8 * sc, row),
                 (i == 0 ? Qt::AlignLeft : Qt::AlignHCenter) | Qt::AlignVCenter, r[i]);
    }
    y += row;
  };
  line(y, 1.6);
  cells(t.header, true);
  line(y, 1.0);
  for (const QStringList& r : t.rows) cells(r, false);
  line(y, 1.6);
}

void paintTextPage(QPainter& p, const QRectF& page, const QString& title, const QStringList& lines,
                   double sc) {
  p.fillRect(page, Qt::white);
  p.setPen(QColor(0x20, 0x20, 0x24));
  p.setFont(pageFont(19 * sc, true));
  p.drawText(QRectF(page.left() + 14 * sc, page.top() + 6 * sc, page.width(), 28 * sc),
             Qt::AlignLeft | Qt::AlignVCenter, title);
  p.setFont(pageFont(14 * sc));
  double y = page.top() + 56 * sc;
  for (const QString& l : lines) {
    const QRectF r(page.left() + 30 * sc, y, page.width() - 60 * sc, page.height());
    const QRectF used = p.boundingRect(r, Qt::TextWordWrap, QStringLiteral("• ") + l);
    p.drawText(r, Qt::TextWordWrap, QStringLiteral("• ") + l);
    y += used.height() + 10 * sc;
  }
}

}  // namespace

WriteResult writePaperFigures(const PaperFigures& figs, const WriteOptions& opt) {
  WriteResult r;
  const QDir dir(opt.dir);
  if (!QDir().mkpath(opt.dir)) {
    r.error = opt.dir + QStringLiteral(": cannot create the folder");
    return r;
  }
  QStringList readme;
  readme << QStringLiteral("The seed paper's figures and tables made by footnav (issue 17).")
         << QString();
  for (const auto& [stem, fig] : figs.figures) {
    const QString name = stem + '.' + opt.format;
    if (!writeFigure(fig, dir.filePath(name), opt.format, opt.size, &r.error)) return r;
    r.written << name;
    readme << QStringLiteral("%1  %2. %3").arg(name, fig.number, fig.caption);
  }
  for (const PaperTable& t : figs.tables) {
    const QString name = t.fileStem + QStringLiteral(".csv");
    if (!writeText(dir.filePath(name), csvText(t), &r.error)) return r;
    r.written << name;
    readme << QStringLiteral("%1  %2. %3").arg(name, t.number, t.caption);
  }
  // Every figure, the tables and what could not be made, in one PDF (A4 landscape).
  const QString pdfName = QStringLiteral("paper_figures.pdf");
  {
    QPdfWriter pdf(dir.filePath(pdfName));
    pdf.setTitle(QStringLiteral("footnav: the seed paper's Figures 8-17 and Tables 2-4"));
    pdf.setCreator(QStringLiteral("footnav"));
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Landscape,
                                  QMarginsF(8, 8, 8, 8), QPageLayout::Millimeter));
    pdf.setResolution(150);
    QPainter p;
    if (!p.begin(&pdf)) {
      r.error = dir.filePath(pdfName) + QStringLiteral(": cannot write the PDF file");
      return r;
    }
    const QRectF page(0, 0, pdf.width(), pdf.height());
    const double sc = std::min(page.width() / 1200.0, page.height() / 800.0);
    bool firstPage = true;
    auto next = [&] {
      if (!firstPage) pdf.newPage();
      firstPage = false;
    };
    for (const auto& fig : figs.figures) {
      next();
      paintFigure(p, page, fig.second, sc);
    }
    for (const PaperTable& t : figs.tables) {
      next();
      paintTable(p, page, t, sc);
    }
    next();
    QStringList last = figs.notes;
    if (figs.notMade.isEmpty()) {
      last << QStringLiteral("Every figure (8-17) and table (2-4) of the paper was made.");
    } else {
      last << figs.notMade;
    }
    paintTextPage(p, page, QStringLiteral("What was made from what, and what could not be made"),
                  last, sc);
    p.end();
  }
  r.written << pdfName;
  readme << QStringLiteral("%1  every figure and table above, and the list below").arg(pdfName);
  readme << QString();
  for (const QString& n : figs.notes) readme << n;
  if (figs.notMade.isEmpty()) {
    readme << QStringLiteral("Every figure (8-17) and table (2-4) of the paper was made.");
  } else {
    readme << QStringLiteral("Not made:");
    for (const QString& n : figs.notMade) readme << QStringLiteral("- ") + n;
  }
  if (!writeText(dir.filePath(QStringLiteral("README.txt")), readme.join('\n') + '\n', &r.error))
    return r;
  r.written << QStringLiteral("README.txt");
  r.ok = true;
  return r;
}

}  // namespace footnav::ui::figures
