// The window's Walk as export data (issues 6 and 13): the walk run again by
// the run host gives the track rows of log-format.md section 4 and the
// footnav-metrics/1 object `footnav-cli process` gives, the receiver counters
// are listed, and the result feeds the track CSV, GeoJSON and the PDF report.
#include "app/export/geo_export.hpp"
#include "app/export/report_pdf.hpp"
#include "app/export/walk_export.hpp"
#include "app/run_host.hpp"
#include "nav/sim/simulator.hpp"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace footnav;
using namespace footnav::app;

namespace {

/// A simulated walk (the seed paper's route, 100 Hz) as the window holds it.
struct SimWalk {
  io::WalkLog log;
  std::vector<TruthPoint> truth;
};

const SimWalk& simWalk() {
  static const SimWalk w = [] {
    sim::SimConfig cfg;
    cfg.fullTruth = false;
    sim::SimResult r = sim::simulate(cfg);
    return SimWalk{std::move(r.log), std::move(r.truth)};
  }();
  return w;
}

std::shared_ptr<Walk> makeWalk(Walk::Origin origin = Walk::Origin::File) {
  const SimWalk& sim = simWalk();
  auto walk = std::make_shared<Walk>(origin, QStringLiteral("paper.csv"));
  walk->source = "/walks/paper.csv";
  walk->rateHz = sim.log.rateHz;
  walk->hasMag = sim.log.hasMag;
  walk->meta = {{"rate_hz", "100"}, {"started", "2026-12-12T10:42:00Z"}};
  walk->truth = sim.truth;
  walk->logStats = sim.log.stats;
  for (const ImuSample& x : sim.log.samples) walk->samples.append(toRecord(x));
  walk->setRun(std::make_shared<Run>(PipelineConfig{}));
  ReceiverCounters c;
  c.bytes = 12345;
  c.framesOk = 201;
  c.crcErrors = 2;
  walk->setCounters(c);
  return walk;
}

void compareRows(const std::vector<io::TrackRow>& a, const std::vector<io::TrackRow>& b) {
  QCOMPARE(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    QCOMPARE(a[i].t, b[i].t);
    QVERIFY(a[i].p == b[i].p && a[i].v == b[i].v && a[i].rpyDeg == b[i].rpyDeg);
    QCOMPARE(a[i].zupt, b[i].zupt);
  }
}

}  // namespace

class TestExportWalk : public QObject {
  Q_OBJECT

 private slots:
  // Issue 13: the window exports the run host's tracks and metrics, the
  // numbers `footnav-cli process` gives for the same samples, bit for bit.
  void tracksAndMetricsAreTheCliRun() {
    const auto walk = makeWalk();
    const WalkExportData d = exportDataFromWalk(*walk);
    QCOMPARE(d.logName, QStringLiteral("/walks/paper.csv"));
    QCOMPARE(d.configSource, QStringLiteral("defaults"));
    QCOMPARE(d.tracks.size(), std::size_t{3});
    QCOMPARE(d.tracks[2].id, EstimatorId::Oekf);
    RunSetup setup;
    setup.truth = simWalk().truth;
    setup.logName = "/walks/paper.csv";
    RunStats stats;
    const RunCollector cli = runLog(simWalk().log, setup, stats);
    for (const ExportTrack& t : d.tracks) compareRows(t.rows, cli.rows(t.id));
    nlohmann::json m1 = metricsJson(cli, setup, stats);
    nlohmann::json m2 = d.metrics;
    m1.erase("processing");
    m2.erase("processing");
    QVERIFY2(m1 == m2, (m1.dump(1) + "\n--\n" + m2.dump(1)).c_str());
    QVERIFY(m2["filters"]["oekf"]["error"].contains("mean_2d_m"));
    QVERIFY(!d.counters.empty());
    QCOMPARE(d.counters[2].second, std::uint64_t{2});  // CRC errors
  }

  // A walk that was live is exported as it ran: as a stream (RunHost::push).
  void aLiveWalkIsExportedAsTheStreamRan() {
    const auto walk = makeWalk(Walk::Origin::Live);
    const WalkExportData d = exportDataFromWalk(*walk);
    RunSetup setup = runSetupFor(*walk, PipelineConfig{});
    RunCollector live(setup.filters, setup);
    RunHost host(setup, [&live](const std::vector<NavEpoch>& b) { live.addAll(b); });
    const auto& samples = simWalk().log.samples;
    for (std::size_t i = 0; i < samples.size(); i += 7) {  // any chunking: same epochs
      host.push(std::span<const ImuSample>(samples).subspan(
                    i, std::min<std::size_t>(7, samples.size() - i)),
                walk->rateHz);
    }
    host.finish(walk->rateHz);
    live.close();
    for (const ExportTrack& t : d.tracks) compareRows(t.rows, live.rows(t.id));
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
             d.tracks[2].rows.size());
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
