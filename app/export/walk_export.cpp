#include "app/export/walk_export.hpp"

#include "app/run_host.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>

#include <cmath>

namespace footnav::app {
namespace {

class WalkExportText {
  Q_DECLARE_TR_FUNCTIONS(WalkExportText)
};

}  // namespace

WalkExportData exportDataFromWalkMeta(const Walk& walk) {
  WalkExportData d;
  d.logName = walk.name();
  d.meta = walk.meta;
  d.truth = walk.truth;
  d.checkpoints = walk.checkpoints;
  const ReceiverCounters c = walk.counters();
  if (walk.origin() == Walk::Origin::Live || c.bytes > 0) {
    d.counters = {{WalkExportText::tr("bytes received"), c.bytes},
                  {WalkExportText::tr("frames ok"), c.framesOk},
                  {WalkExportText::tr("CRC errors"), c.crcErrors},
                  {WalkExportText::tr("lost samples"), c.lostSamples},
                  {WalkExportText::tr("rejected samples"), c.rejectedSamples},
                  {WalkExportText::tr("bad text lines"), c.badTextLines},
                  {WalkExportText::tr("bytes skipped"), c.bytesSkipped}};
  }
  return d;
}

WalkExportData exportDataFromWalk(const Walk& walk, const QString& configSource) {
  WalkExportData d = exportDataFromWalkMeta(walk);
  if (!walk.run()) return d;
  // The tracks and metrics are the run host's at full precision (issue 13):
  // the walk run again, as `footnav-cli process` runs it, not the window's
  // compact records.
  const WalkRun again = runWalkAgain(walk);
  fillFromRun(d, again.setup, *again.run, again.stats);
  if (!configSource.isEmpty()) d.configSource = configSource;
  return d;
}

void fillFromRun(WalkExportData& d, const RunSetup& setup, const RunCollector& run,
                 const RunStats& stats) {
  d.config = setup.config;
  d.configSource = QString::fromStdString(setup.configSource);
  d.logName = QString::fromStdString(setup.logName);
  d.truth = setup.truth;
  d.checkpoints = setup.checkpoints;
  d.aligned = stats.headingAligned ? QStringLiteral("heading@1m") : QString();
  d.tracks.clear();
  for (EstimatorId id : {EstimatorId::Ins, EstimatorId::Kf, EstimatorId::Oekf}) {
    if (!setup.filters[static_cast<std::size_t>(id)]) continue;
    ExportTrack t{id, run.rows(id)};
    if (!t.rows.empty()) d.tracks.push_back(std::move(t));
  }
  d.metrics = metricsJson(run, setup, stats);
}

WalkExportResult exportWalkTo(const Walk& walk, const QString& dir,
                              const std::optional<GeoAnchor>& anchor, const ReportOptions& report,
                              const MapSetup* map) {
  WalkExportResult res;
  if (!walk.run()) {
    res.message = WalkExportText::tr("There is no walk to export.");
    return res;
  }
  const WalkRun again = runWalkAgain(walk, map);
  const std::string d = dir.toStdString();
  try {
    writeOutputs(d, *again.run, again.setup, again.stats.headingAligned);
  } catch (const std::exception& e) {
    res.message = QString::fromUtf8(e.what());
    return res;
  }
  for (const char* f : {"track_ins.csv", "track_kf.csv", "track_oekf.csv", "zupt.csv"})
    res.files << QDir(dir).filePath(QString::fromLatin1(f));
  if (again.run->hasMap()) res.files << QDir(dir).filePath(QStringLiteral("track_map.csv"));
  WalkExportData data = exportDataFromWalkMeta(walk);
  fillFromRun(data, again.setup, *again.run, again.stats);
  const QString metricsPath = QDir(dir).filePath(QStringLiteral("metrics.json"));
  QFile mf(metricsPath);
  const QByteArray json = QByteArray::fromStdString(data.metrics.dump(2)) + '\n';
  if (!mf.open(QIODevice::WriteOnly | QIODevice::Truncate) || mf.write(json) != json.size()) {
    res.message =
        WalkExportText::tr("Could not write %1.").arg(QDir::toNativeSeparators(metricsPath));
    return res;
  }
  mf.close();
  res.files << metricsPath;
  const QString pdf = QDir(dir).filePath(QStringLiteral("report.pdf"));
  const ReportResult r = writeReportPdf(pdf, data, report);
  if (!r.ok) {
    res.message = r.message;
    return res;
  }
  res.files << pdf;
  if (anchor) {
    const QString geo = QDir(dir).filePath(QStringLiteral("tracks.geojson"));
    const ExportResult g = exportTracks(data, TrackFormat::GeoJson, geo, anchor);
    if (!g.ok) {
      res.message = g.message;
      return res;
    }
    res.files << geo;
  }
  res.ok = true;
  res.message =
      WalkExportText::tr("Wrote %n file(s) to %1.", nullptr, static_cast<int>(res.files.size()))
          .arg(QDir::toNativeSeparators(dir));
  return res;
}

}  // namespace footnav::app
