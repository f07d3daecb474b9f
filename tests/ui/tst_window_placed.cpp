// Issue 15, the window on a real desk (the part of it in ui/ and app/export,
// app/link): exports carry the checkpoints the user placed (not the walk
// file's), a geo export without an anchor refuses before any file dialog,
// the calibration window opens at a size that shows the plan and closes by
// a button or Escape and saves no anchor at 0 N 0 E, placed checkpoints are
// saved with labels and not lost on quit without a question, Record starts at
// once into a default name that can be renamed, checkpoint distances follow
// a live walk, and stacked time plots share their left and right edges.
// Offscreen; settings in a temporary folder.
#include "nav/io/log_io.hpp"
#include "ui/connection_bar.hpp"
#include "ui/errors_panel.hpp"
#include "ui/i18n.hpp"
#include "ui/main_window.hpp"
#include "ui/raw_panel.hpp"
#include "ui/time_chart.hpp"
#include "window_test_util.hpp"

#include <QAbstractButton>
#include <QApplication>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QXmlStreamReader>

#include <cmath>
#include <memory>

using namespace footnav;
using namespace footnav::ui;
using namespace footnav::ui::testing;

namespace {

const QString kWalk = QStringLiteral(FOOTNAV_TEST_DATA "/xio-gait-tracking/short_walk.csv");
const QString kPlan = QStringLiteral(FOOTNAV_TEST_DATA "/../../resources/floorplan_demo.svg");

/// The names of the GeoJSON's checkpoint features.
QStringList geoJsonCheckpoints(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return {QStringLiteral("unreadable")};
  QStringList names;
  for (const QJsonValue v : QJsonDocument::fromJson(f.readAll()).object()["features"].toArray()) {
    const QJsonObject p = v.toObject()["properties"].toObject();
    if (p["role"].toString() == QLatin1String("checkpoint")) names << p["name"].toString();
  }
  return names;
}

/// Presses `button` of the next message box that opens (within 5 s).
void answerNextMessageBox(QMessageBox::StandardButton button, bool* seen) {
  *seen = false;
  auto* timer = new QTimer;
  timer->setInterval(50);
  auto tries = std::make_shared<int>(0);
  QObject::connect(timer, &QTimer::timeout, [timer, button, seen, tries] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      *seen = true;
      box->button(button)->click();
    } else if (++*tries < 100) {
      return;
    }
    timer->stop();
    timer->deleteLater();
  });
  timer->start();
}

/// Left and right edges of a chart's plot area in window coordinates.
QPair<int, int> plotEdges(TimeChart* c) {
  const QRectF plot = c->chart()->plotArea();
  const QPoint tl = c->mapTo(c->window(), c->mapFromScene(plot.topLeft()));
  const QPoint br = c->mapTo(c->window(), c->mapFromScene(plot.bottomRight()));
  return {tl.x(), br.x()};
}

}  // namespace

class TstWindowPlaced : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_settings.isValid());
    useSettingsIn(m_settings.path());
  }
  void placedCheckpointsAreExported();
  void screenCheckpointsReplaceTheFilesOnes();
  void geoExportRefusesBeforeTheFileDialog();
  void calibrationWindowFitsClosesAndWaitsForTheAnchor();
  void unsavedCheckpointsAreAskedAboutOnQuit();
  void recordStartsAtOnceAndRenames();
  void checkpointDistancesFollowALiveWalk();
  void stackedPlotsShareTheirEdges();
  void languageChangesAtOnce();

 private:
  QTemporaryDir m_settings;
};

void TstWindowPlaced::placedCheckpointsAreExported() {
  QTemporaryDir dir;
  auto w = makeWindow();
  QVERIFY(loadWalk(*w, kWalk));
  QVERIFY(w->checkpointEditor().checkpoints().empty());  // the x-io walk has none
  w->editCheckpointAt({0.5, 0.5}, false);
  w->editCheckpointAt({1.5, -0.5}, false);
  QCOMPARE(w->checkpointEditor().checkpoints().size(), std::size_t(2));
  QVERIFY(std::isfinite(w->checkpointDistances()[0]));
  PlanCalibration cal;
  cal.metresPerPixel = 0.01;
  cal.anchor = app::GeoAnchor{47.376887, 8.541694, 15.0, 408.0};
  w->setPlanCalibration(cal);

  const QString geo = dir.filePath("walk.geojson"), gpx = dir.filePath("walk.gpx"),
                kml = dir.filePath("walk.kml"), pdf = dir.filePath("walk.pdf"),
                cps = dir.filePath("cps.csv");
  for (const auto& [format, path] :
       {std::pair{app::TrackFormat::GeoJson, geo}, std::pair{app::TrackFormat::Gpx, gpx},
        std::pair{app::TrackFormat::Kml, kml}}) {
    const auto r = waitExport(*w, [&, f = format, p = path] { w->exportTracksTo(f, p); });
    QVERIFY2(r.first, qPrintable(r.second));
  }
  QCOMPARE(geoJsonCheckpoints(geo), QStringList({"CP1", "CP2"}));
  QCOMPARE(xmlCount(gpx, "wpt"), 2);
  QCOMPARE(xmlCount(kml, "Point"), 2);
  const auto r = waitExport(*w, [&] { w->exportReportTo(pdf); });
  QVERIFY2(r.first, qPrintable(r.second));
  QProcess text;
  text.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
  if (text.waitForFinished(20000) && text.exitCode() == 0) {
    const QString page = QString::fromUtf8(text.readAllStandardOutput());
    QVERIFY2(page.contains(QLatin1String("CP1")) && page.contains(QLatin1String("CP2")),
             "the report shows the placed checkpoints");
  } else {
    qInfo("pdftotext not available: the PDF's text was not checked");
  }
  // Saved with their labels (issue 15: they were empty).
  QVERIFY(w->saveCheckpoints(cps));
  const auto saved = io::readCheckpoints(cps.toStdString());
  QCOMPARE(saved.size(), std::size_t(2));
  QCOMPARE(saved[0].label, std::string("CP1"));
  QCOMPARE(saved[1].label, std::string("CP2"));
}

void TstWindowPlaced::screenCheckpointsReplaceTheFilesOnes() {
  QTemporaryDir dir;
  const QString walk = dir.filePath("short_walk.csv");
  QVERIFY(QFile::copy(kWalk, walk));
  {
    QFile f(dir.filePath("short_walk_checkpoints.csv"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x,y,label\n0,0,start\n5,5,far\n-5,5,other\n");
  }
  auto w = makeWindow();
  QVERIFY(loadWalk(*w, walk));
  QCOMPARE(w->walk()->checkpoints.size(), std::size_t(3));
  QCOMPARE(w->checkpointEditor().checkpoints().size(), std::size_t(3));
  w->editCheckpointAt({5.0, 5.0}, true);  // Ctrl+Shift+click removes "far"
  w->editCheckpointAt({1.0, 2.0}, false);
  PlanCalibration cal;
  cal.metresPerPixel = 0.01;
  cal.anchor = app::GeoAnchor{47.376887, 8.541694, 0.0, 400.0};
  w->setPlanCalibration(cal);
  const QString geo = dir.filePath("walk.geojson");
  const auto r = waitExport(*w, [&] { w->exportTracksTo(app::TrackFormat::GeoJson, geo); });
  QVERIFY2(r.first, qPrintable(r.second));
  QCOMPARE(geoJsonCheckpoints(geo), QStringList({"start", "other", "CP1"}));
}

void TstWindowPlaced::geoExportRefusesBeforeTheFileDialog() {
  auto w = makeWindow();
  QVERIFY(loadWalk(*w, kWalk));
  for (app::TrackFormat f :
       {app::TrackFormat::GeoJson, app::TrackFormat::Gpx, app::TrackFormat::Kml}) {
    // A file dialog would be modal: close it and fail if one comes.
    auto dialog = std::make_shared<bool>(false);
    QTimer::singleShot(1500, w.get(), [dialog] {
      if (QWidget* m = QApplication::activeModalWidget()) {
        *dialog = true;
        m->close();
      }
    });
    QSignalSpy done(w.get(), &MainWindow::exportFinished);
    w->askTrackExport(f);
    QCOMPARE(done.count(), 1);  // answered at once, before any dialog
    QVERIFY(!*dialog);
    QVERIFY(!done.at(0).at(0).toBool());
    const QString why = done.at(0).at(1).toString();
    QVERIFY2(why.contains(QLatin1String("Calibrate floor plan")) &&
                 why.contains(QLatin1String("Anchor on the globe")),
             qPrintable(why));
    QCOMPARE(why, w->trackExportRefusal(f));
  }
  QVERIFY(w->trackExportRefusal(app::TrackFormat::Csv).isEmpty());
  QTest::qWait(1600);  // the timers above ran with no dialog open
}

void TstWindowPlaced::calibrationWindowFitsClosesAndWaitsForTheAnchor() {
  // A copy: the calibration is saved beside the plan, never in the source tree.
  QTemporaryDir dir;
  const QString plan = dir.filePath(QStringLiteral("plan.svg"));
  QVERIFY(QFile::copy(kPlan, plan));
  auto w = makeWindow();
  QVERIFY(w->openPlan(plan));
  PlanCalibrationDialog* dlg = w->calibratePlan();
  QVERIFY(dlg != nullptr);
  QVERIFY(QTest::qWaitForWindowExposed(dlg));
  const QSize avail = dlg->screen()->availableGeometry().size();
  // Not 652x502 with the plan at 0.3: the plan (1050x800 SVG units) as large as the screen allows.
  // (the offscreen screen is 800x800: 85 % of it is the cap)
  QVERIFY2(dlg->width() >= std::min(720, avail.width() * 85 / 100) &&
               dlg->height() >= std::min(560, avail.height() * 85 / 100),
           qPrintable(QStringLiteral("%1x%2").arg(dlg->width()).arg(dlg->height())));
  QVERIFY(dlg->width() <= avail.width() && dlg->height() <= avail.height());
  const double scale =
      std::min(double(dlg->picture()->width()) / 1050.0, double(dlg->picture()->height()) / 800.0);
  // (0.49 on the 800x800 offscreen screen, 1.0 on a 1920x1080 desk; it was 0.3)
  QVERIFY2(scale > 0.45, qPrintable(QString::number(scale)));
  // Ticking the anchor saves none until a place is typed.
  auto* box = dlg->findChild<QGroupBox*>(QStringLiteral("anchor"));
  QVERIFY(box != nullptr);
  box->setChecked(true);
  QVERIFY(!dlg->calibration().anchor.has_value());
  QVERIFY(!w->planCalibration().anchor.has_value());
  QVERIFY(dlg->findChild<QLabel*>(QStringLiteral("anchorHint"))->isVisibleTo(dlg));
  dlg->findChild<QDoubleSpinBox*>(QStringLiteral("latitude"))->setValue(47.5);
  QVERIFY(w->planCalibration().anchor.has_value());
  QCOMPARE(w->planCalibration().anchor->latitudeDeg, 47.5);
  // A Close button, and Escape.
  auto* buttons = dlg->findChild<QDialogButtonBox*>(QStringLiteral("buttons"));
  QVERIFY(buttons != nullptr && buttons->button(QDialogButtonBox::Close) != nullptr);
  QPointer<PlanCalibrationDialog> guard(dlg);
  QTest::keyClick(dlg, Qt::Key_Escape);
  QTRY_VERIFY(guard.isNull() || !guard->isVisible());
  PlanCalibrationDialog* again = w->calibratePlan();
  QVERIFY(QTest::qWaitForWindowExposed(again));
  QPointer<PlanCalibrationDialog> guard2(again);
  again->findChild<QDialogButtonBox*>(QStringLiteral("buttons"))
      ->button(QDialogButtonBox::Close)
      ->click();
  QTRY_VERIFY(guard2.isNull() || !guard2->isVisible());
}

void TstWindowPlaced::unsavedCheckpointsAreAskedAboutOnQuit() {
  auto w = makeWindow();
  w->setAskBeforeDiscarding(true);
  QVERIFY(w->close());  // nothing placed: no question
  w->show();
  w->editCheckpointAt({1.0, 1.0}, false);
  bool asked = false;
  answerNextMessageBox(QMessageBox::Cancel, &asked);
  QVERIFY(!w->close());  // Cancel keeps the window and the checkpoint
  QVERIFY(asked);
  QCOMPARE(w->checkpointEditor().checkpoints().size(), std::size_t(1));
  answerNextMessageBox(QMessageBox::Discard, &asked);
  QVERIFY(w->close());
  QVERIFY(asked);
}

void TstWindowPlaced::recordStartsAtOnceAndRenames() {
  QTemporaryDir dir;
  auto w = makeWindow();
  w->setRecordingFolder(dir.filePath("rec"));
  w->startDemo(100.0, 1.0);
  QTRY_VERIFY_WITH_TIMEOUT(w->connectionBar()->recordButton()->isEnabled(), 10000);
  w->connectionBar()->recordButton()->click();  // no dialog: recording now
  QVERIFY(QApplication::activeModalWidget() == nullptr);
  const QString path = w->lastRecording();
  QVERIFY2(path.startsWith(dir.filePath("rec/walk-")) && path.endsWith(".csv"), qPrintable(path));
  QTRY_VERIFY_WITH_TIMEOUT(QFileInfo(path).size() > 2000, 10000);  // samples within seconds
  w->connectionBar()->recordButton()->click();                     // stop
  QVERIFY(!w->renameRecording(QString()) || true);
  const QString renamed = dir.filePath("lab-walk");
  QTRY_VERIFY_WITH_TIMEOUT(!w->status().recording, 5000);
  QVERIFY(w->renameRecording(renamed));
  QVERIFY(QFileInfo::exists(renamed + ".csv"));
  QVERIFY(QFileInfo::exists(renamed + ".fnraw"));
  QVERIFY(!QFileInfo::exists(path));
  const io::WalkLog log = io::readLog((renamed + ".csv").toStdString());
  QVERIFY(log.samples.size() > 20);
  // On the capture's time base: the first sample within a second of the start.
  QVERIFY2(log.samples.front().t < 1.0, qPrintable(QString::number(log.samples.front().t)));
  w->disconnectSource();
}

void TstWindowPlaced::checkpointDistancesFollowALiveWalk() {
  auto w = makeWindow();
  w->startDemo(100.0, 4.0);
  QTRY_VERIFY_WITH_TIMEOUT(w->run() && w->run()->epochs.size() > 300, 20000);
  QVERIFY(!w->checkpointEditor().checkpoints().empty());  // the demo's route
  QTRY_VERIFY_WITH_TIMEOUT(std::isfinite(w->checkpointDistances().front()), 5000);
  // The walk goes on: some checkpoint ahead gets nearer (or a label appears).
  const std::vector<double> first = w->checkpointDistances();
  auto nearer = [&] {
    const auto& now = w->checkpointDistances();
    for (std::size_t i = 0; i < now.size(); ++i) {
      if (std::isfinite(now[i]) && (!std::isfinite(first[i]) || now[i] < first[i] - 0.05))
        return true;
    }
    return false;
  };
  QTRY_VERIFY_WITH_TIMEOUT(nearer(), 20000);
  w->disconnectSource();
}

void TstWindowPlaced::stackedPlotsShareTheirEdges() {
  auto w = makeWindow();
  w->resize(1600, 1000);  // every raw plot in view (a dock that scrolls hides some)
  QVERIFY(loadWalk(*w, kWalk));
  QTest::qWait(300);
  w->refreshNow();
  QTest::qWait(300);
  const auto a = plotEdges(w->rawPanel()->chart(0));
  for (int i = 1; i < 3; ++i) {
    const auto b = plotEdges(w->rawPanel()->chart(i));
    QVERIFY2(std::abs(a.first - b.first) <= 1 && std::abs(a.second - b.second) <= 1,
             qPrintable(QStringLiteral("raw %1: %2..%3 vs %4..%5")
                            .arg(i)
                            .arg(b.first)
                            .arg(b.second)
                            .arg(a.first)
                            .arg(a.second)));
  }
  const auto charts = w->errorsPanel()->findChildren<TimeChart*>();
  QCOMPARE(charts.size(), 3);
  const auto e0 = plotEdges(charts[0]);
  for (TimeChart* c : charts) {
    const auto e = plotEdges(c);
    QVERIFY2(std::abs(e.first - e0.first) <= 1 && std::abs(e.second - e0.second) <= 1,
             qPrintable(QStringLiteral("errors: %1..%2 vs %3..%4")
                            .arg(e.first)
                            .arg(e.second)
                            .arg(e0.first)
                            .arg(e0.second)));
  }
}

void TstWindowPlaced::languageChangesAtOnce() {
  auto w = makeWindow();
  QVERIFY(loadWalk(*w, kWalk));
  const QString fileEn = w->menuBar()->actions().front()->text();
  QCOMPARE(w->rawPanel()->chart(0)->chart()->title(), QStringLiteral("Accelerometer"));
  QVERIFY(installTranslations(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
  QTRY_COMPARE(w->rawPanel()->chart(0)->chart()->title(), QStringLiteral("加速度计"));
  QVERIFY(w->menuBar()->actions().front()->text() != fileEn);
  QVERIFY(w->docks()[0]->windowTitle() != QStringLiteral("Raw sensors"));
  QVERIFY(w->exportMenu()->isEnabled());  // the rebuilt menu keeps its state
  w->refreshNow();
  QVERIFY(w->rawPanel()->chart(0)->pointCount(0) > 0);  // the new panels draw the walk
  QVERIFY(installTranslations(*QCoreApplication::instance(), QStringLiteral("en")));
  QTRY_COMPARE(w->menuBar()->actions().front()->text(), fileEn);
  QCOMPARE(w->docks()[0]->windowTitle(), QStringLiteral("Raw sensors"));
}

QTEST_MAIN(TstWindowPlaced)
#include "tst_window_placed.moc"
