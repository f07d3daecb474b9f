// footnav-cli analyze: sensor error analysis of a still recording (cli.md "analyze";
// algorithms.md 9): overlapping Allan deviation and Haar wavelet variance per axis,
// the fitted noise terms of the seed paper's Tables 2 and 3, optionally a plot and the
// filter's process noise.
#include "app/cli/common.hpp"
#include "nav/analysis/allan.hpp"
#include "nav/analysis/noise_fit.hpp"
#include "nav/io/log_io.hpp"
#include "ui/figures/allan_plot.hpp"

#include <nlohmann/json.hpp>

#include <QFileInfo>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace footnav::cli {
namespace {

namespace fa = footnav::analysis;

struct AxisSpec {
  const char* name;
  fa::SensorKind kind;
  int index;  ///< 0..2 within its triad
};

constexpr std::array<AxisSpec, 9> kAxes = {{
    {"ax", fa::SensorKind::Accelerometer, 0},
    {"ay", fa::SensorKind::Accelerometer, 1},
    {"az", fa::SensorKind::Accelerometer, 2},
    {"gx", fa::SensorKind::Gyroscope, 0},
    {"gy", fa::SensorKind::Gyroscope, 1},
    {"gz", fa::SensorKind::Gyroscope, 2},
    {"mx", fa::SensorKind::Magnetometer, 0},
    {"my", fa::SensorKind::Magnetometer, 1},
    {"mz", fa::SensorKind::Magnetometer, 2},
}};

struct AxisResult {
  const AxisSpec* spec;
  fa::AllanCurve curve;
  std::vector<fa::WaveletVariancePoint> wavelet;
  fa::NoiseTerms terms;
};

double axisValue(const ImuSample& s, const AxisSpec& a) {
  switch (a.kind) {
    case fa::SensorKind::Accelerometer:
      return s.acc[a.index];
    case fa::SensorKind::Gyroscope:
      return s.gyr[a.index];
    case fa::SensorKind::Magnetometer:
      return s.mag[a.index];
  }
  return 0.0;
}

const char* unitOf(fa::SensorKind k) {
  switch (k) {
    case fa::SensorKind::Accelerometer:
      return "m/s^2";
    case fa::SensorKind::Gyroscope:
      return "rad/s";
    case fa::SensorKind::Magnetometer:
      return "uT";
  }
  return "";
}

/// Axes named in --columns (all nine by default; magnetometer only if the log has it).
std::vector<const AxisSpec*> selectAxes(const QString& columns, bool explicitColumns,
                                        QString* error) {
  std::vector<const AxisSpec*> out;
  for (const QString& c : columns.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
    const std::string name = c.trimmed().toStdString();
    const AxisSpec* found = nullptr;
    for (const auto& a : kAxes) {
      if (name == a.name) found = &a;
    }
    if (!found) {
      *error = QStringLiteral("unknown column '%1' (ax,ay,az,gx,gy,gz,mx,my,mz)").arg(c);
      return {};
    }
    if (std::find(out.begin(), out.end(), found) == out.end()) out.push_back(found);
  }
  if (out.empty() && explicitColumns) *error = QStringLiteral("--columns names no axis");
  return out;
}

std::string formatValue(const std::optional<double>& v) {
  if (!v) return "unresolved";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", *v);
  return buf;
}

void printTable(const io::WalkLog& log, const std::vector<AxisResult>& results) {
  std::printf("Sensor error analysis: %zu samples at %.6g Hz (%.1f s)\n", log.samples.size(),
              log.rateHz, static_cast<double>(log.samples.size()) / log.rateHz);
  std::printf(
      "Overlapping Allan deviation (IEEE 952); terms read off fixed-slope lines "
      "(algorithms.md 9.1).\n");
  for (const auto& r : results) {
    std::printf("\n%s [%s]  tau %.3g .. %.4g s, %zu points\n", r.spec->name, unitOf(r.spec->kind),
                r.curve.points.front().tau, r.curve.points.back().tau, r.curve.points.size());
    for (const auto& row : fa::reportRows(r.spec->kind, r.terms)) {
      std::printf("  %-26s %12s  %s\n", row.label.c_str(), formatValue(row.value).c_str(),
                  row.value ? row.unit.c_str() : "");
    }
  }
}

nlohmann::json pairs(const fa::AllanCurve& c) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : c.points) a.push_back({p.tau, p.adev});
  return a;
}

nlohmann::json toJson(const io::WalkLog& log, const std::vector<AxisResult>& results) {
  nlohmann::json axes = nlohmann::json::object();
  for (const auto& r : results) {
    nlohmann::json j = fa::reportTerms(r.spec->kind, r.terms);
    j["adev"] = pairs(r.curve);
    nlohmann::json ci = nlohmann::json::array();
    for (const auto& p : r.curve.points) ci.push_back({p.tau, p.lo, p.hi});
    j["adev_ci"] = ci;
    nlohmann::json wv = nlohmann::json::array();
    for (const auto& p : r.wavelet) wv.push_back({p.tau, p.variance});
    j["haar_wavelet_variance"] = wv;
    axes[r.spec->name] = j;
  }
  return {{"format", "footnav-analysis/1"},
          {"rate_hz", log.rateHz},
          {"samples", log.samples.size()},
          {"axes", axes}};
}

nlohmann::json processNoise(const std::vector<AxisResult>& results, double inflation) {
  std::array<fa::NoiseTerms, 3> acc{}, gyro{};
  for (const auto& r : results) {
    if (r.spec->kind == fa::SensorKind::Accelerometer) acc[r.spec->index] = r.terms;
    if (r.spec->kind == fa::SensorKind::Gyroscope) gyro[r.spec->index] = r.terms;
  }
  return fa::processNoiseJson(acc, gyro, inflation);
}

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption json("json", "Print the result as JSON (cli.md).");
  const QCommandLineOption plot("plot", "Write the log-log Allan deviation with the fitted lines.",
                                "FILE.png|FILE.svg");
  const QCommandLineOption columns("columns", "Axes to analyse (default: all in the log).",
                                   "ax,ay,az,gx,gy,gz,mx,my,mz");
  const QCommandLineOption noiseOut(
      "process-noise",
      "Also write the filter's process noise {\"kf\":{\"noise\":...}} (pipeline config JSON).",
      "FILE.json");
  const QCommandLineOption inflation(
      "inflation", "Factor on the process noise (1 = as measured; ZUPT tuning is 5-65x).", "X",
      "1");
  const QCommandLineOption perDecade("per-decade", "Cluster times per decade.", "N", "10");
  for (const auto* o : {&json, &plot, &columns, &noiseOut, &inflation, &perDecade}) p.addOption(*o);
  p.addPositionalArgument("STATIC_LOG", "Log recorded with the module at rest.");
  if (auto rc = parseArgs(p, args,
                          QStringLiteral("Sensor error analysis of a still recording: Allan "
                                         "deviation, wavelet variance, noise terms.")))
    return *rc;
  const QString cmd = QStringLiteral("analyze");
  if (p.positionalArguments().size() != 1) return usageError(cmd, "expected one STATIC_LOG");
  bool ok = false;
  const double infl = p.value(inflation).toDouble(&ok);
  if (!ok || !(infl > 0.0)) return usageError(cmd, "--inflation must be a positive number");
  const int perDec = p.value(perDecade).toInt(&ok);
  if (!ok || perDec < 1 || perDec > 100) return usageError(cmd, "--per-decade must be 1..100");
  QString err;
  auto axes = selectAxes(p.value(columns), p.isSet(columns), &err);
  if (!err.isEmpty()) return usageError(cmd, err);
  if (p.isSet(plot)) {
    const QString suffix = QFileInfo(p.value(plot)).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg")) {
      return usageError(cmd, "--plot file must end in .png or .svg");
    }
  }

  const std::string path = p.positionalArguments().front().toStdString();
  io::WalkLog log;
  try {
    log = io::readLog(path);
  } catch (const io::InputError& e) {
    return inputError(cmd, e.what());
  }
  if (!(log.rateHz > 0.0)) return inputError(cmd, path + ": the sample rate is unknown");
  if (axes.empty()) {
    for (const auto& a : kAxes) {
      if (a.kind != fa::SensorKind::Magnetometer || log.hasMag) axes.push_back(&a);
    }
  }
  if (log.stats.gaps > 0) {
    std::fprintf(stderr,
                 "footnav-cli analyze: warning: %s has %zu gaps (%zu samples lost); the Allan "
                 "deviation assumes a uniform rate\n",
                 path.c_str(), log.stats.gaps, log.stats.lostSamples);
  }

  std::vector<AxisResult> results;
  const double tau0 = 1.0 / log.rateHz;
  for (const AxisSpec* a : axes) {
    std::vector<double> y;
    y.reserve(log.samples.size());
    std::size_t missing = 0;
    for (const auto& s : log.samples) {
      const double v = axisValue(s, *a);
      if (std::isfinite(v)) {
        y.push_back(v);
      } else {
        ++missing;
      }
    }
    if (missing > 0) {
      // A magnetometer at a lower rate, or dropouts: the series is not uniform.
      std::fprintf(stderr,
                   "footnav-cli analyze: %s: %zu of %zu samples have no %s reading; axis "
                   "skipped\n",
                   path.c_str(), missing, log.samples.size(), a->name);
      continue;
    }
    AxisResult r{a, {}, {}, {}};
    // Cluster sizes up to N/5, so at least 5 samples give one point (m = 1).
    const auto ms = fa::logSpacedClusterSizes(y.size(), perDec);
    if (ms.empty()) {
      return inputError(cmd, path + ": " + std::to_string(y.size()) +
                                 " samples are too few for an Allan deviation (at least 5 "
                                 "needed; an hour or more at rest resolves the long-term "
                                 "terms)");
    }
    r.curve = fa::overlappingAllan(y, tau0, ms);
    r.wavelet = fa::haarWaveletVariance(y, tau0);
    r.terms = fa::fitNoiseTerms(r.curve);
    results.push_back(std::move(r));
  }
  if (results.empty()) return inputError(cmd, path + ": no axis could be analysed");

  if (p.isSet(json)) {
    std::printf("%s\n", toJson(log, results).dump(2).c_str());
  } else {
    printTable(log, results);
  }
  if (p.isSet(noiseOut)) {
    std::ofstream out(p.value(noiseOut).toStdString());
    out << processNoise(results, infl).dump(2) << '\n';
    if (!out) {
      return inputError(cmd, p.value(noiseOut).toStdString() + ": cannot write the file");
    }
  }
  if (p.isSet(plot)) {
    std::vector<ui::AllanPlotSeries> series;
    series.reserve(results.size());
    for (const auto& r : results) {
      series.push_back({QString::fromLatin1(r.spec->name), r.curve, r.terms});
    }
    const QString title = QStringLiteral("Allan deviation of %1 (%2 s at %3 Hz)")
                              .arg(QFileInfo(QString::fromStdString(path)).fileName())
                              .arg(static_cast<double>(log.samples.size()) / log.rateHz, 0, 'f', 0)
                              .arg(log.rateHz);
    if (!ui::renderAllanPlot(series, title, p.value(plot), &err)) {
      return inputError(cmd, err.toStdString());
    }
  }
  return kExitOk;
}

const Registrar kRegistrar("analyze",
                           "Sensor error analysis of a still recording (Allan deviation, noise "
                           "terms)",
                           run);

}  // namespace
}  // namespace footnav::cli
