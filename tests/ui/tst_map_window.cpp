// The map estimator in the window (issue 14), offscreen: the worker's map
// stage gives the bytes the CLI's RunCollector gives for the same epochs and
// seed (live and smoothed), and a file walk opened in the window with its plan
// follows `footnav-cli process --plan`'s track_map.csv; "Set start" by mouse
// sets the pose, saves it beside the walk and re-runs; a start inside a wall
// loses the walk and the banner says so; the demo walks its office with the
// map track. Settings live in a temporary folder.
#include "../app/cli_run.hpp"
#include "../map_office_walk.hpp"
#include "app/run_host.hpp"
#include "app/map_stage.hpp"
#include "app/plan_walls.hpp"
#include "nav/map/scenario.hpp"
#include "ui/banner.hpp"
#include "ui/floor_plan_panel.hpp"
#include "ui/main_window.hpp"

#include <QFile>
#include <QLabel>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <span>
#include <sstream>

using namespace footnav;
using namespace footnav::ui;

namespace {

QList<link::PortInfo> noPorts() { return {}; }

std::unique_ptr<MainWindow> makeWindow() {
  auto w = std::make_unique<MainWindow>(app::defaultSourceFactory(), noPorts);
  w->resize(1400, 900);
  w->show();
  return w;
}

std::string written(const std::vector<io::TrackRow>& rows) {
  std::ostringstream os;
  io::writeTrack(os, rows, {});
  return os.str();
}

std::vector<io::TrackRow> rowsOf(const app::ChunkedStore<app::MapRec>& store) {
  std::vector<io::TrackRow> rows;
  for (std::size_t i = 0; i < store.size(); ++i) rows.push_back(app::toTrackRow(store[i]));
  return rows;
}

/// The data lines of a track file (its comments name the run, not the track).
}  // namespace

class TstMapWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_settingsDir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_settingsDir.path());
    QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")).clear();
    QVERIFY(m_dir.isValid());
    // A simulated office walk with its plan, written as the CLI writes them.
    m_walk = m_dir.filePath("office.csv");
    m_plan = m_dir.filePath("office.png");
    const testing::CliRun sim =
        testing::runCli({"simulate", "--floor", "office", "--floor-length", "120", "--seed", "3",
                         "--noise", "consumer", "--no-magnetometer", "--out", m_walk, "--truth",
                         m_dir.filePath("office_truth.csv"), "--plan-out", m_plan});
    QVERIFY2(sim.code == 0, sim.err.constData());
  }
  void mapStageGivesTheCliBytes();
  void fileWalkInTheWindowFollowsTheCliTrack();
  void setStartByMouseSetsSavesAndReruns();
  void startInAWallLosesTheWalkAndSaysSo();
  void demoWalksItsOfficeWithTheMapTrack();

 private:
  bool openWalk(MainWindow& w) {
    QSignalSpy loaded(&w, &MainWindow::loadFinished);
    w.openFile(m_walk);
    if (!loaded.wait(120000) || !loaded.at(0).at(0).toBool()) return false;
    w.refreshNow();
    return true;
  }
  QTemporaryDir m_settingsDir;
  QTemporaryDir m_dir;
  QString m_walk;
  QString m_plan;
};

void TstMapWindow::mapStageGivesTheCliBytes() {
  const testing::OfficeWalk walk = testing::officeWalk(5, 80.0);
  const auto& walls = walk.walls;
  const auto& epochs = walk.epochs;
  QVERIFY(epochs.size() > 1000);

  app::RunSetup setup;
  setup.walls = walls;
  setup.mapStart = walk.start;
  setup.mapConfig.seed = 7;
  app::RunCollector cli(setup.filters, setup);
  cli.addAll(epochs);

  app::Run run(PipelineConfig{});
  map::MapConfig cfg = setup.mapConfig;
  cfg.keepHistory = true;
  app::MapStage stage(walls, cfg, *setup.mapStart,
                      std::shared_ptr<app::MapTrack>(std::shared_ptr<app::MapTrack>(), &run.map));
  stage.push(epochs);

  cli.close(false);  // the live (forward) track
  QCOMPARE(run.map.live.size(), epochs.size());
  QVERIFY(written(rowsOf(run.map.live)) == written(cli.mapRows()));
  cli.close(true);  // the forward-backward one
  stage.finish(true);
  QVERIFY(run.map.smoothedReady.load());
  QVERIFY(written(rowsOf(run.map.smoothed)) == written(cli.mapRows()));
  QVERIFY(written(rowsOf(run.map.smoothed)) != written(rowsOf(run.map.live)));
  // The snapshot carries the cloud and the counters the window shows.
  const app::MapSnapshot snap = run.map.snapshot();
  QCOMPARE(snap.strides, cli.mapFilter()->stats().strides);
  QCOMPARE(snap.reinits, cli.mapFilter()->stats().reinits);
  QVERIFY(!snap.particles.empty() && snap.particles.size() <= 400);
}

void TstMapWindow::fileWalkInTheWindowFollowsTheCliTrack() {
  const QString out = m_dir.filePath("cli");
  const testing::CliRun proc =
      testing::runCli({"process", m_walk, "--truth", m_dir.filePath("office_truth.csv"), "--plan",
                       m_plan, "--out", out});
  QVERIFY2(proc.code == 0, proc.err.constData());
  QFile cliTrack(out + "/track_map.csv");
  QVERIFY(cliTrack.open(QIODevice::ReadOnly));

  auto w = makeWindow();
  QVERIFY(w->openPlan(m_plan));
  QVERIFY(w->mapWalls() != nullptr);
  QVERIFY(openWalk(*w));
  const auto run = w->run();
  QVERIFY(run && run->map.active.load());
  QVERIFY(run->map.smoothedReady.load());  // a finished file walk shows the smoothed track
  QCOMPARE(run->map.smoothed.size(), run->epochs.size());
  // The window's samples are the CLI's (double, issue 13) and its epochs come
  // from the same run host, so the smoothed track is the CLI's to the
  // printed digit (mapStageGivesTheCliBytes: the same epochs, the same bytes).
  std::vector<std::pair<double, map::Vec2>> cli;
  for (const QByteArray& line : cliTrack.readAll().split('\n')) {
    const QList<QByteArray> f = line.split(',');
    bool ok = false;
    const double t = f.value(0).toDouble(&ok);
    if (ok && f.size() > 2) cli.emplace_back(t, map::Vec2(f[1].toDouble(), f[2].toDouble()));
  }
  QVERIFY(cli.size() + 1 >= run->map.smoothed.size() && cli.size() <= run->map.smoothed.size() + 1);
  double worst = 0.0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < run->map.smoothed.size(); ++i) {
    const app::MapRec& r = run->map.smoothed[i];
    while (k + 1 < cli.size() && cli[k].first < r.t - 1e-9) ++k;
    if (std::abs(cli[k].first - r.t) > 1e-6) continue;
    worst = std::max(worst, (cli[k].second - map::Vec2(r.x, r.y)).norm());
  }
  QVERIFY2(worst < 2e-6, qPrintable(QString::number(worst)));
  // Drawn, with its own toggle and the confidence readout.
  FloorPlanPanel* panel = w->floorPlanPanel();
  QVERIFY(panel->view()->mapSmoothed());
  QVERIFY(panel->view()->mapTrackPoints() > 10);
  QVERIFY(panel->mapReadout()->text().contains("particles"));
  panel->mapToggle()->setChecked(false);
  QVERIFY(!panel->view()->mapVisible());
  panel->mapToggle()->setChecked(true);
}

void TstMapWindow::setStartByMouseSetsSavesAndReruns() {
  QFile::remove(app::startPosePath(m_walk));
  auto w = makeWindow();
  QVERIFY(w->openPlan(m_plan));
  QVERIFY(openWalk(*w));
  FloorPlanView* view = w->floorPlanPanel()->view();
  const map::MapStart truthStart = view->mapSnapshot().start;
  // Press 3 m east of where the truth starts, drag 60 px straight up (north).
  const QPointF at(truthStart.position.x() + 3.0, truthStart.position.y());
  const QPoint press = view->worldToScreen(at).toPoint();
  w->floorPlanPanel()->setStartButton()->click();
  QVERIFY(view->startMode());
  QSignalSpy rerun(w.get(), &MainWindow::rerunFinished);
  QTest::mousePress(view, Qt::LeftButton, {}, press);
  QTest::mouseMove(view, press + QPoint(0, -30));
  QTest::mouseRelease(view, Qt::LeftButton, {}, press + QPoint(0, -60));
  QVERIFY(!view->startMode());
  QVERIFY(w->mapStart().has_value());
  const double tol = 1.0 / view->scale();  // a pixel
  QVERIFY(std::abs(w->mapStart()->position.x() - at.x()) < tol);
  QVERIFY(std::abs(w->mapStart()->position.y() - at.y()) < tol);
  QVERIFY(std::abs(w->mapStart()->yawDeg - 90.0) < 1.0);
  // Saved beside the walk, and the walk re-run with it.
  QString error;
  const auto saved = app::readStartPose(m_walk, &error);
  QVERIFY2(saved.has_value(), qPrintable(error));
  QCOMPARE(saved->yawDeg, w->mapStart()->yawDeg);
  QVERIFY(rerun.wait(120000));
  w->refreshNow();
  const app::MapSnapshot snap = w->run()->map.snapshot();
  QCOMPARE(snap.start.position.x(), w->mapStart()->position.x());
  QCOMPARE(snap.start.yawDeg, w->mapStart()->yawDeg);
  // Reopening the walk reads the saved pose again.
  QVERIFY(openWalk(*w));
  QVERIFY(w->mapStart().has_value());
  QCOMPARE(w->mapStart()->yawDeg, saved->yawDeg);
  QFile::remove(app::startPosePath(m_walk));
}

void TstMapWindow::startInAWallLosesTheWalkAndSaysSo() {
  QFile::remove(app::startPosePath(m_walk));
  auto w = makeWindow();
  QVERIFY(w->openPlan(m_plan));
  QVERIFY(openWalk(*w));
  QCOMPARE(w->run()->map.snapshot().reinits, std::size_t{0});  // from the truth: held
  QVERIFY(!w->banner()->isActive());
  // The building's outer wall, 7 cm inside its lower-left corner (walls are 0.15 m).
  QVERIFY(w->mapWalls()->wallAt(map::Vec2(0.07, 5.0)));
  QSignalSpy rerun(w.get(), &MainWindow::rerunFinished);
  w->setMapStart(map::MapStart{map::Vec2(0.07, 5.0), 0.0});
  QVERIFY(rerun.wait(120000));
  w->refreshNow();
  const app::MapSnapshot snap = w->run()->map.snapshot();
  QVERIFY(snap.reinits > 0);
  QVERIFY(w->banner()->isActive());
  QVERIFY(w->banner()->text().contains("Map estimator"));
  QVERIFY(w->floorPlanPanel()->mapReadout()->text().contains("lost"));
  QFile::remove(app::startPosePath(m_walk));
}

void TstMapWindow::demoWalksItsOfficeWithTheMapTrack() {
  auto w = makeWindow();
  w->startDemo(100.0, 8.0);
  QTRY_VERIFY_WITH_TIMEOUT(w->run() && w->run()->map.snapshot().strides > 8, 30000);
  w->refreshNow();
  const auto run = w->run();
  QVERIFY(run->map.active.load());
  QVERIFY(run->map.live.size() > 500);
  QVERIFY(w->mapWalls() != nullptr);  // the demo's generated office
  QVERIFY(w->floorPlanPanel()->view()->mapTrackPoints() > 2);
  // Held on the plan: inside the office's outline, never lost.
  const map::SimFloor floor = app::demoFloor(100.0);
  for (std::size_t i = 0; i < run->map.live.size(); ++i) {
    const app::MapRec& r = run->map.live[i];
    QVERIFY(r.x > 0.0 && r.x < floor.width && r.y > 0.0 && r.y < floor.height);
  }
  QCOMPARE(run->map.snapshot().reinits, std::size_t{0});
  w->disconnectSource();
}

QTEST_MAIN(TstMapWindow)
#include "tst_map_window.moc"
