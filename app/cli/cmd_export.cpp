// footnav-cli export: what the window's File > Export writes, for scripts
// (issue 13): track CSVs, GeoJSON, GPX, KML and the PDF report of a walk, the
// tracks and metrics from the run host (the same as `process`), the geo
// formats through the plan's anchor (--plan), the checkpoints from --checkpoints.
#include "app/cli/common.hpp"
#include "app/export/walk_export.hpp"
#include "app/plan_walls.hpp"
#include "app/run_host.hpp"
#include "app/walk_file.hpp"
#include "nav/config_json.hpp"

#include <QDir>
#include <QImage>

#include <cstdio>

namespace footnav::cli {
namespace {

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption out("out", "Folder for the files (created).", "DIR");
  const QCommandLineOption formats(
      "formats",
      "Any of csv,geojson,gpx,kml,pdf (default: all; the geo formats need --plan "
      "with an anchor).",
      "LIST", "csv,geojson,gpx,kml,pdf");
  const QCommandLineOption truth("truth", "Reference trajectory.", "TRUTH");
  const QCommandLineOption checkpoints("checkpoints", "Checkpoint file (x,y[,label]).", "CSV");
  const QCommandLineOption config("config", "Parameters (the JSON the window's settings save).",
                                  "JSON");
  const QCommandLineOption plan(
      "plan",
      "Calibrated floor plan (PLAN.footnav.json beside it): drawn in the report, its "
      "anchor places the geo formats.",
      "PLAN");
  const QCommandLineOption foot("foot", "Which foot of a two-foot log or truth.", "FOOT", "left");
  const QCommandLineOption rate("rate", "Sample rate of a log without time stamps (raw6), Hz.",
                                "HZ");
  p.addOptions({out, formats, truth, checkpoints, config, plan, foot, rate});
  p.addPositionalArgument("LOG", "Walk log or capture (every layout `process` reads).");
  if (auto rc = parseArgs(p, args, "Write a walk's track CSVs, GeoJSON, GPX, KML and PDF report."))
    return *rc;
  const QString cmd = QStringLiteral("export");
  if (p.positionalArguments().size() != 1) return usageError(cmd, "expects exactly one LOG");
  if (!p.isSet(out)) return usageError(cmd, "needs --out DIR");
  QStringList wanted;
  for (const QString& f : p.value(formats).split(',', Qt::SkipEmptyParts)) {
    const QString n = f.trimmed().toLower();
    if (!QStringList{"csv", "geojson", "gpx", "kml", "pdf"}.contains(n))
      return usageError(cmd,
                        QStringLiteral("unknown format '%1' (csv, geojson, gpx, kml, pdf)").arg(n));
    wanted << n;
  }
  const QString fl = p.value(foot).toLower();
  if (fl != "left" && fl != "right") return usageError(cmd, "--foot takes left or right");

  app::RunSetup setup;
  setup.logName = p.positionalArguments().first().toStdString();
  app::WalkFileRequest req;
  req.path = setup.logName;
  req.read.foot = fl == "right" ? io::Foot::Right : io::Foot::Left;
  req.read.skipBadRows = true;  // counted in the metrics, as the window does
  if (p.isSet(rate)) {
    bool ok = false;
    req.read.rateHz = p.value(rate).toDouble(&ok);
    if (!ok || !(req.read.rateHz > 0.0))
      return usageError(cmd, "--rate takes a positive number of Hz");
  }
  if (p.isSet(truth)) req.truthPath = p.value(truth).toStdString();
  if (p.isSet(checkpoints)) req.checkpointsPath = p.value(checkpoints).toStdString();
  app::WalkFile file;
  try {
    if (p.isSet(config)) {
      setup.config = loadConfigFile(p.value(config).toStdString());
      setup.configSource = p.value(config).toStdString();
    }
    file = app::loadWalkFile(req);
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  if (file.log.samples.empty())
    return inputError(cmd, setup.logName + ": the log holds no samples");
  setup.truth = std::move(file.truth);
  setup.checkpoints = std::move(file.checkpoints);

  std::optional<app::GeoAnchor> anchor;
  app::ReportOptions report;
  if (p.isSet(plan)) {
    QString why;
    const auto frame = app::readPlanFrame(p.value(plan), &why);
    if (!frame) return inputError(cmd, why.toStdString());
    anchor = app::readPlanAnchor(p.value(plan), &why);
    if (!why.isEmpty()) return inputError(cmd, why.toStdString());
    report.plan = QImage(p.value(plan));
    report.planToLocal = app::planToLocal(*frame);
  }
  const bool geo = wanted.contains("geojson") || wanted.contains("gpx") || wanted.contains("kml");
  if (geo && !anchor && p.isSet(formats)) {
    return inputError(cmd, app::noAnchorMessage().toStdString() +
                               " (footnav-cli export: pass --plan with an anchored calibration)");
  }

  app::RunStats stats;
  const app::RunCollector collector = app::runLog(file.log, setup, stats);
  app::WalkExportData data;
  data.meta = file.log.meta;
  app::fillFromRun(data, setup, collector, stats);
  const QString dir = p.value(out);
  if (!QDir().mkpath(dir)) return inputError(cmd, dir.toStdString() + ": cannot create the folder");
  int written = 0;
  const auto check = [&](bool ok, const QString& message) {
    std::fprintf(ok ? stdout : stderr, "%s\n", qPrintable(message));
    written += ok ? 1 : 0;
    return ok;
  };
  bool ok = true;
  if (wanted.contains("csv")) {
    const app::ExportResult r = app::exportTracks(data, app::TrackFormat::Csv, dir, std::nullopt);
    ok = check(r.ok, r.message) && ok;
  }
  for (const auto& [name, format] :
       {std::pair{"geojson", app::TrackFormat::GeoJson}, std::pair{"gpx", app::TrackFormat::Gpx},
        std::pair{"kml", app::TrackFormat::Kml}}) {
    if (!wanted.contains(QString::fromLatin1(name))) continue;
    if (!anchor) continue;  // said once below
    const QString path = QDir(dir).filePath(QStringLiteral("tracks.") + QString::fromLatin1(name));
    const app::ExportResult r = app::exportTracks(data, format, path, anchor);
    ok = check(r.ok, r.message) && ok;
  }
  if (geo && !anchor) {
    std::fprintf(stderr, "footnav-cli export: the geo formats were skipped: %s\n",
                 qPrintable(app::noAnchorMessage()));
  }
  if (wanted.contains("pdf")) {
    const app::ReportResult r =
        app::writeReportPdf(QDir(dir).filePath(QStringLiteral("report.pdf")), data, report);
    ok = check(r.ok, r.message) && ok;
  }
  return ok ? kExitOk : kExitBadInput;
}

const Registrar kRegistrar("export", "Write a walk's track CSVs, GeoJSON, GPX, KML and PDF report.",
                           run);

}  // namespace
}  // namespace footnav::cli
