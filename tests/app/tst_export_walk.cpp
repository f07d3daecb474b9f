// The window's Walk as export data (issue 6): the run's epochs become the
// track rows of log-format.md section 4 for each estimator, the worker's
// RunSummary becomes the footnav-metrics/1 object, the receiver counters are
// listed, and the result feeds the track CSV, GeoJSON and the PDF report.
#include "app/export/geo_export.hpp"
#include "app/export/report_pdf.hpp"
#include "app/export/walk_export.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace footnav;
using namespace footnav::app;

namespace {

std::shared_ptr<Walk> makeWalk() {
  auto walk = std::make_shared<Walk>(Walk::Origin::Live, QStringLiteral("/dev/ttyUSB0"));
  walk->rateHz = 100.0;
  walk->meta = {{"rate_hz", "100"}, {"started", "2026-12-12T10:42:00Z"}};
  walk->truth = {{0.0, Vec3(0, 0, 0)}, {2.0, Vec3(2, 0, 0)}};
  auto run = std::make_shared<Run>(PipelineConfig{});
  for (int k = 0; k <= 200; ++k) {
    SampleRec s;
    s.t = 0.01 * k;
    walk->samples.append(s);
    EpochRec e;
    e.t = s.t;
    for (std::size_t i = 0; i < kEstimatorCount; ++i) {
      e.est[i].p = {static_cast<float>(0.01 * k), static_cast<float>(0.001 * i * k), 0.0f};
      e.est[i].setVelocity(Vec3(1.0, 0.0, 0.0));
      e.est[i].rpyDeg = {0.0f, 0.0f, 90.0f};
    }
    if (k % 50 < 20) e.flags |= kFlagStance;
    run->epochs.append(e);
  }
  run->stances.append({0.0, 0.19, 0, 19});
  RunSummary sum;
  sum.reference = QStringLiteral("truth");
  for (auto& m : sum.est) {
    m.valid = true;
    m.east = {-0.1, 0.2, 0.05, 1.5, 98.5};
    m.north = {-0.3, 0.1, 0.07, 2.5, 97.5};
    m.rmse2dM = 0.09;
    m.cep50M = 0.04;
    m.cep95M = 0.12;
    m.distanceM = 2.0;
  }
  run->setSummary(sum);
  walk->setRun(run);
  ReceiverCounters c;
  c.bytes = 12345;
  c.framesOk = 201;
  c.crcErrors = 2;
  walk->setCounters(c);
  return walk;
}

}  // namespace

class TestExportWalk : public QObject {
  Q_OBJECT

 private slots:
  void tracksAndMetricsFromTheRun() {
    const auto walk = makeWalk();
    const WalkExportData d = exportDataFromWalk(*walk);
    QCOMPARE(d.logName, QStringLiteral("/dev/ttyUSB0"));
    QCOMPARE(d.tracks.size(), std::size_t{3});
    QCOMPARE(d.tracks[2].id, EstimatorId::Oekf);
    QCOMPARE(d.tracks[2].rows.size(), std::size_t{201});
    const io::TrackRow& r = d.tracks[2].rows[100];
    QVERIFY(std::abs(r.p.x() - 1.0) < 1e-6 && std::abs(r.p.y() - 0.2) < 1e-6);
    QVERIFY(std::abs(r.v.x() - 1.0) < 1e-9);
    QCOMPARE(r.rpyDeg.z(), 90.0);
    QVERIFY(d.tracks[0].rows[0].zupt && !d.tracks[0].rows[30].zupt);
    const auto& m = d.metrics;
    QCOMPARE(m["format"].get<std::string>(), std::string("footnav-metrics/1"));
    QCOMPARE(m["log"]["samples"].get<int>(), 201);
    QCOMPARE(m["zupt"]["intervals"].get<int>(), 1);
    QCOMPARE(m["filters"]["kf"]["error"]["north"]["confidence_pct"].get<double>(), 97.5);
    QCOMPARE(m["filters"]["oekf"]["error"]["cep95_m"].get<double>(), 0.12);
    QCOMPARE(m["filters"]["ins"]["final"][0].get<double>(), 2.0);
    QVERIFY(!d.counters.empty());
    QCOMPARE(d.counters[2].second, std::uint64_t{2});  // CRC errors
  }

  void walkWithoutRunExportsNothing() {
    Walk walk(Walk::Origin::File, QStringLiteral("a.csv"));
    const WalkExportData d = exportDataFromWalk(walk);
    QVERIFY(d.tracks.empty());
    QTemporaryDir dir;
    QVERIFY(!exportTracks(d, TrackFormat::Csv, dir.path(), std::nullopt).ok);
  }

  void feedsEveryExport() {
    QTemporaryDir dir;
    const WalkExportData d = exportDataFromWalk(*makeWalk());
    QVERIFY(exportTracks(d, TrackFormat::Csv, dir.filePath("tracks"), std::nullopt).ok);
    QCOMPARE(io::readTrack(dir.filePath("tracks/track_oekf.csv").toStdString()).size(),
             std::size_t{201});
    QVERIFY(exportTracks(d, TrackFormat::GeoJson, dir.filePath("w.geojson"),
                         GeoAnchor{52.0, 13.0, 0.0, 0.0})
                .ok);
    const ReportResult rep = writeReportPdf(dir.filePath("w.pdf"), d);
    QVERIFY2(rep.ok, qPrintable(rep.message));
    QFile f(dir.filePath("w.pdf"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.read(4), QByteArray("%PDF"));
  }
};

QTEST_MAIN(TestExportWalk)
#include "tst_export_walk.moc"
