// The window's issue-6 wiring, offscreen ("What it must show"): every export
// through the window's own code path writes a file that parses; a detector
// threshold changed in the settings dialog and applied changes the OEKF track
// and leaves the "before" track; a two-click calibration in the window's plan
// gives the right scale and is reused when the plan is reopened; checkpoints
// are edited by Ctrl+click; the zh_CN translation loads; the dock layout
// survives a restart. Settings live in a temporary folder, never the user's.
#include "ui/floor_plan_panel.hpp"
#include "ui/i18n.hpp"
#include "ui/main_window.hpp"
#include "ui/settings_dialog.hpp"
#include "window_test_util.hpp"

#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <memory>

using namespace footnav;
using namespace footnav::ui;
using footnav::ui::testing::makeWindow;
using footnav::ui::testing::waitExport;
using footnav::ui::testing::xmlCount;

namespace {

const QString kWalk = QStringLiteral(FOOTNAV_TEST_DATA "/xio-gait-tracking/short_walk.csv");

/// The window's store (as app::AppSettings: organization and application "footnav").
QSettings store() { return QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")); }

bool loadWalk(MainWindow& w) { return footnav::ui::testing::loadWalk(w, kWalk); }

QPointF finalOekf(const MainWindow& w) {
  const auto run = w.run();
  const auto& p = run->epochs[run->epochs.size() - 1].est[2].p;
  return {p[0], p[1]};
}

}  // namespace

class TstWindowIssue6 : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_settingsDir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_settingsDir.path());
    store().clear();
  }
  void exportsThroughTheWindowWriteFilesThatParse();
  void demoReportCarriesTheDemoPlan();
  void applyingAThresholdChangesTheTrackAndKeepsTheBefore();
  void calibrationClicksGiveTheScaleAndAreReused();
  void ctrlClickAddsACheckpointWithItsDistance();
  void zhCnTranslationLoads();
  void layoutSurvivesARestart();

 private:
  QTemporaryDir m_settingsDir;
};

void TstWindowIssue6::exportsThroughTheWindowWriteFilesThatParse() {
  QTemporaryDir dir;
  auto w = makeWindow();
  QVERIFY(!w->exportMenu()->isEnabled());  // no walk yet
  QVERIFY(loadWalk(*w));
  QVERIFY(w->exportMenu()->isEnabled());

  // Without an anchor a geo export refuses with the export's own sentence, in the banner.
  const QString noAnchor = dir.filePath("none.geojson");
  auto r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::GeoJson, noAnchor); });
  QVERIFY(!r.first);
  QCOMPARE(r.second, app::noAnchorMessage());
  QVERIFY(!QFile::exists(noAnchor));

  PlanCalibration cal;
  cal.metresPerPixel = 0.01;
  cal.anchor = app::GeoAnchor{47.376887, 8.541694, 15.0, 400.0};
  w->setPlanCalibration(cal);

  const QString geo = dir.filePath("walk.geojson");
  r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::GeoJson, geo); });
  QVERIFY2(r.first, qPrintable(r.second));
  QFile gf(geo);
  QVERIFY(gf.open(QIODevice::ReadOnly));
  QJsonParseError perr;
  const QJsonDocument doc = QJsonDocument::fromJson(gf.readAll(), &perr);
  QVERIFY2(perr.error == QJsonParseError::NoError, qPrintable(perr.errorString()));
  QCOMPARE(doc.object().value("type").toString(), QStringLiteral("FeatureCollection"));
  QVERIFY(doc.object().value("features").toArray().size() >= 3);  // INS, KF, OEKF

  const QString gpx = dir.filePath("walk.gpx");
  r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::Gpx, gpx); });
  QVERIFY2(r.first, qPrintable(r.second));
  QVERIFY(xmlCount(gpx, "trkpt") > 100);

  const QString kml = dir.filePath("walk.kml");
  r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::Kml, kml); });
  QVERIFY2(r.first, qPrintable(r.second));
  QVERIFY(xmlCount(kml, "Placemark") >= 3);

  const QString csvDir = dir.filePath("tracks");
  QVERIFY(QDir().mkpath(csvDir));
  r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::Csv, csvDir); });
  QVERIFY2(r.first, qPrintable(r.second));
  QFile oekf(csvDir + "/track_oekf.csv");
  QVERIFY(oekf.open(QIODevice::ReadOnly));
  QVERIFY(oekf.readAll().count('\n') > 100);

  const QString pdf = dir.filePath("report.pdf");
  r = waitExport(*w, [&] { w->exportReportTo(pdf); });
  QVERIFY2(r.first, qPrintable(r.second));
  QFile pf(pdf);
  QVERIFY(pf.open(QIODevice::ReadOnly));
  QCOMPARE(pf.read(4), QByteArray("%PDF"));
  const QString pdfinfo = QStandardPaths::findExecutable("pdfinfo");
  if (!pdfinfo.isEmpty()) {
    QProcess p;
    p.start(pdfinfo, {pdf});
    QVERIFY(p.waitForFinished(10000));
    QCOMPARE(p.exitCode(), 0);
    QVERIFY(QString::fromUtf8(p.readAllStandardOutput())
                .contains(QRegularExpression("Pages:\\s+1\\b")));
  }

  // Screenshots: the window as PNG, the floor-plan dock as SVG.
  const QString png = dir.filePath("window.png");
  auto shot = w->exportScreenshotTo(nullptr, png);
  QVERIFY2(shot.ok, qPrintable(shot.message));
  QCOMPARE(QImage(png).size(), w->size());
  const QString svg = dir.filePath("floor.svg");
  shot = w->exportScreenshotTo(w->docks()[3]->widget(), svg);
  QVERIFY2(shot.ok, qPrintable(shot.message));
  QCOMPARE(xmlCount(svg, "svg"), 1);
}

void TstWindowIssue6::demoReportCarriesTheDemoPlan() {
  QTemporaryDir dir;
  auto w = makeWindow();
  w->startDemo(100.0, 4.0);
  QTRY_VERIFY_WITH_TIMEOUT(w->exportMenu()->isEnabled() && w->status().samples > 300, 10000);
  const QString pdf = dir.filePath("demo.pdf");
  const auto r = waitExport(*w, [&] { w->exportReportTo(pdf); });
  QVERIFY2(r.first, qPrintable(r.second));
  QFile pf(pdf);
  QVERIFY(pf.open(QIODevice::ReadOnly));
  QCOMPARE(pf.read(4), QByteArray("%PDF"));
  QVERIFY(pf.size() > 20000);  // the plan image is embedded
  w->disconnectSource();
}

void TstWindowIssue6::applyingAThresholdChangesTheTrackAndKeepsTheBefore() {
  auto w = makeWindow();
  QVERIFY(loadWalk(*w));
  const QPointF before = finalOekf(*w);
  const auto firstRun = w->run();

  SettingsDialog* dlg = w->openSettings();
  auto* gyro = qobject_cast<QDoubleSpinBox*>(dlg->editor("detector.gyroMax"));
  QVERIFY(gyro);
  QCOMPARE(gyro->value(), PipelineConfig{}.detector.gyroMax);
  gyro->setValue(0.3);
  QSignalSpy rerun(w.get(), &MainWindow::rerunFinished);
  dlg->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Apply)->click();
  QVERIFY(rerun.wait(60000));
  QVERIFY2(rerun.at(0).at(0).toBool(), qPrintable(rerun.at(0).at(1).toString()));
  w->refreshNow();

  QVERIFY(w->run() != firstRun);
  QCOMPARE(w->run()->config().detector.gyroMax, 0.3);
  QCOMPARE(w->config().detector.gyroMax, 0.3);
  const QPointF after = finalOekf(*w);
  QVERIFY2(QLineF(before, after).length() > 0.001,
           qPrintable(QStringLiteral("final OEKF %1,%2 -> %3,%4")
                          .arg(before.x())
                          .arg(before.y())
                          .arg(after.x())
                          .arg(after.y())));
  FloorPlanView* view = w->floorPlanPanel()->view();
  QVERIFY(view->hasBeforeTracks());
  QVERIFY(view->beforeTrackPoints(2) > 20);
  QVERIFY(view->trackPoints(2) > 20);
  // The parameters are remembered as JSON.
  QVERIFY(store().value("pipeline/config").toString().contains("gyroMax"));
  w->dismissBefore();
  QVERIFY(!view->hasBeforeTracks());
  delete dlg;
}

void TstWindowIssue6::calibrationClicksGiveTheScaleAndAreReused() {
  QTemporaryDir dir;
  const QString plan = dir.filePath("plan.png");
  QImage img(400, 300, QImage::Format_RGB32);
  img.fill(Qt::white);
  QVERIFY(img.save(plan));
  {
    auto w = makeWindow();
    QVERIFY(w->openPlan(plan));
    QVERIFY(!w->planCalibration().isCalibrated());
    PlanCalibrationDialog* dlg = w->calibratePlan();
    QVERIFY(dlg);
    QVERIFY(QTest::qWaitForWindowExposed(dlg));
    QTest::mouseClick(dlg->picture(), Qt::LeftButton, {}, dlg->widgetPoint({100, 150}));
    QTest::mouseClick(dlg->picture(), Qt::LeftButton, {}, dlg->widgetPoint({300, 150}));
    QVERIFY(dlg->clicks().ready());
    QVERIFY(std::abs(dlg->clicks().pixels() - 200.0) < 2.0);  // widget rounding
    dlg->findChild<QDoubleSpinBox*>("distance")->setValue(5.0);
    dlg->findChild<QPushButton*>("applyScale")->click();
    const double expected = 5.0 / dlg->clicks().pixels();
    QVERIFY(std::abs(expected - 0.025) < 3e-4);
    QCOMPARE(w->planCalibration().metresPerPixel, expected);
    QVERIFY(QFile::exists(PlanCalibration::sidecarPath(plan)));
    delete dlg;
  }
  auto again = makeWindow();
  QVERIFY(again->openPlan(plan));
  QVERIFY(std::abs(again->planCalibration().metresPerPixel - 0.025) < 3e-4);
  QCOMPARE(store().value("plan/path").toString(), QFileInfo(plan).absoluteFilePath());
}

void TstWindowIssue6::ctrlClickAddsACheckpointWithItsDistance() {
  QTemporaryDir dir;
  auto w = makeWindow();
  QVERIFY(loadWalk(*w));
  FloorPlanView* view = w->floorPlanPanel()->view();
  const std::size_t n0 = w->checkpointEditor().checkpoints().size();
  const QPointF onTrack = view->markerPosition(2);
  const QPoint at = view->worldToScreen(onTrack).toPoint();
  QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier, at);
  QCOMPARE(w->checkpointEditor().checkpoints().size(), n0 + 1);
  QCOMPARE(w->checkpointDistances().size(), n0 + 1);
  QVERIFY(w->checkpointDistances().back() < 0.2);  // put on the OEKF track's marker

  const QString path = dir.filePath("cps.csv");
  QVERIFY(w->saveCheckpoints(path));
  QTest::mouseClick(view, Qt::LeftButton, Qt::ControlModifier | Qt::ShiftModifier, at);
  QCOMPARE(w->checkpointEditor().checkpoints().size(), n0);
  QVERIFY(w->openCheckpoints(path));
  QCOMPARE(w->checkpointEditor().checkpoints().size(), n0 + 1);
}

void TstWindowIssue6::zhCnTranslationLoads() {
  QVERIFY(installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
  QCOMPARE(installedLanguage(), QStringLiteral("zh_CN"));
  {
    auto w = makeWindow();
    const QString file = w->menuBar()->actions().first()->text();
    QVERIFY2(file != QStringLiteral("&File"), qPrintable(file));
    // Strings added after the last lupdate are English until it runs again; the
    // menus that existed then are translated.
  }
  QVERIFY(installTranslations(*QCoreApplication::instance(), QStringLiteral("en")));
}

void TstWindowIssue6::layoutSurvivesARestart() {
  QByteArray saved;
  std::array<Qt::DockWidgetArea, 5> areas{};
  std::array<bool, 5> floating{}, hidden{};
  {
    auto w = makeWindow();
    w->restoreLayout();
    w->docks()[1]->setFloating(true);
    w->docks()[2]->hide();
    QTest::qWait(50);
    saved = w->saveState();
    for (std::size_t i = 0; i < 5; ++i) {
      areas[i] = w->dockWidgetArea(w->docks()[i]);
      floating[i] = w->docks()[i]->isFloating();
      hidden[i] = w->docks()[i]->isHidden();
    }
    w->close();  // closeEvent stores geometry and state
  }
  auto w = makeWindow();
  w->restoreLayout();
  QTest::qWait(50);
  QVERIFY(w->docks()[1]->isFloating());
  QVERIFY(w->docks()[2]->isHidden());
  QVERIFY(!w->docks()[3]->isFloating());
  for (std::size_t i = 0; i < 5; ++i) {
    QCOMPARE(w->dockWidgetArea(w->docks()[i]), areas[i]);
    QCOMPARE(w->docks()[i]->isFloating(), floating[i]);
    QCOMPARE(w->docks()[i]->isHidden(), hidden[i]);
  }
  QCOMPARE(store().value("window/state").toByteArray().isEmpty(), false);
  w->resetLayout();  // Reset layout still works after a restore
  for (QDockWidget* d : w->docks()) QVERIFY(!d->isFloating() && d->isVisible());
}

QTEST_MAIN(TstWindowIssue6)
#include "tst_window_issue6.moc"
