// The window's issue-17 views, offscreen: the denoised overlay on the raw sensors
// and the raw attitude beside the fused one (both computed off the GUI thread),
// the ZUPT panel's velocity tab per estimator, and File > Export > Paper figures
// writing what `footnav-cli figures` writes. Settings live in a temporary folder.
#include "ui/attitude_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/raw_panel.hpp"
#include "ui/zupt_panel.hpp"

#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace footnav;
using namespace footnav::ui;

namespace {
QList<link::PortInfo> noPorts() { return {}; }
}  // namespace

class TstWindowFigures : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_settingsDir.isValid());
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_settingsDir.path());
    QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")).clear();
    QVERIFY(m_data.isValid());
    QProcess p;
    p.start(QStringLiteral(FOOTNAV_CLI),
            {"simulate", "--route", "paper", "--out", m_data.filePath("walk.csv"), "--truth",
             m_data.filePath("truth.csv"), "--seed", "3"});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
  }

  void overlaysVelocityAndPaperFigures() {
    auto w = std::make_unique<MainWindow>(app::defaultSourceFactory(), noPorts);
    w->resize(1500, 950);
    w->show();
    QSignalSpy loaded(w.get(), &MainWindow::loadFinished);
    w->openFile(m_data.filePath("walk.csv"));
    QVERIFY(loaded.wait(60000));
    QVERIFY(loaded.at(0).at(0).toBool());
    w->refreshNow();
    const std::size_t samples = w->run() ? w->walk()->samples.size() : 0;
    QVERIFY(samples > 1000);

    // Denoised overlay: lines 3-5 of the accelerometer and gyroscope charts.
    RawPanel* raw = w->rawPanel();
    QCOMPARE(raw->chart(0)->pointCount(3), 0);
    raw->setDenoisedShown(true);
    QTRY_VERIFY_WITH_TIMEOUT((w->refreshNow(), raw->denoised().size() == samples), 30000);
    QVERIFY(raw->denoised().error().isEmpty());
    w->refreshNow();
    QVERIFY(raw->chart(0)->pointCount(3) > 100);
    QVERIFY(raw->chart(1)->pointCount(5) > 100);

    // Raw attitude beside the fused one: lines 3-5 of the attitude chart.
    AttitudePanel* att = w->attitudePanel();
    att->setRawShown(true);
    QTRY_VERIFY_WITH_TIMEOUT((w->refreshNow(), att->raw().size() == samples), 30000);
    w->refreshNow();
    QVERIFY(att->chart()->pointCount(3) > 100);  // raw roll
    QVERIFY(att->chart()->pointCount(5) > 100);  // raw yaw: the walk has a magnetometer

    // Velocity tab: east, north, up and ground speed of the chosen estimator.
    ZuptPanel* zupt = w->zuptPanel();
    zupt->showVelocity(1);
    w->refreshNow();
    for (int l = 0; l < 4; ++l) QVERIFY(zupt->velocityChart()->pointCount(l) > 100);
    if (qEnvironmentVariableIsSet("FOOTNAV_SHOT"))
      w->grab().save(qEnvironmentVariable("FOOTNAV_SHOT"));

    // File > Export > Paper figures: the CLI's files.
    QTemporaryDir out;
    QSignalSpy done(w.get(), &MainWindow::exportFinished);
    w->exportPaperFiguresTo(out.path());
    QVERIFY(done.wait(120000));
    QVERIFY2(done.at(0).at(0).toBool(), qPrintable(done.at(0).at(1).toString()));
    for (const char* f : {"fig10.png", "fig12.png", "fig13.png", "fig14.png", "fig15.png",
                          "paper_figures.pdf", "README.txt"}) {
      QVERIFY2(QFileInfo(QDir(out.path()).filePath(f)).size() > 0, f);
    }
    QCOMPARE(QImage(QDir(out.path()).filePath("fig14.png")).size(), QSize(1200, 800));
    QFile readme(QDir(out.path()).filePath("README.txt"));
    QVERIFY(readme.open(QIODevice::ReadOnly));
    QVERIFY(readme.readAll().contains("Figures 8-9"));  // 2 s still start: no Allan figures
  }

 private:
  QTemporaryDir m_settingsDir;
  QTemporaryDir m_data;
};

QTEST_MAIN(TstWindowFigures)
#include "tst_window_figures.moc"
