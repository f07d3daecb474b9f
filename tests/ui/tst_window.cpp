// The window, offscreen (issue 5, "What it must show"): the demo produces
// samples and a growing track; each real file draws all three tracks; a
// virtual module on a pty shows live data; the cursor is shared; a
// disconnect shows the banner and the link comes back.
#include "app/link/virtual_module.hpp"
#include "ui/attitude_panel.hpp"
#include "ui/banner.hpp"
#include "ui/connection_bar.hpp"
#include "ui/errors_panel.hpp"
#include "ui/floor_plan_panel.hpp"
#include "ui/main_window.hpp"
#include "ui/raw_panel.hpp"
#include "ui/timeline_bar.hpp"
#include "ui/zupt_panel.hpp"

#include <QComboBox>
#include <QDockWidget>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace footnav;
using namespace footnav::ui;

namespace {

const QString kData = QStringLiteral(FOOTNAV_TEST_DATA);

QList<link::PortInfo> noPorts() { return {}; }

std::unique_ptr<MainWindow> makeWindow() {
  auto w = std::make_unique<MainWindow>(app::defaultSourceFactory(), noPorts);
  w->resize(1600, 1000);
  w->show();
  return w;
}

/// Pumps a virtual module into a pty, in the test's thread.
class PtyModule {
 public:
  explicit PtyModule(const std::string& linkPath)
      : m_link(linkPath),
        m_module(link::VirtualModule::simulatedWalk("paper", 100.0, 1),
                 link::VirtualModuleConfig{}) {
    m_clock.start();
    m_timer.setInterval(10);
    QObject::connect(&m_timer, &QTimer::timeout, [this] { pump(); });
    m_timer.start();
  }
  bool plugIn() {
    std::string err;
    m_pty = std::make_unique<link::PtyServer>();
    if (!m_pty->open(&err)) return false;
    if (!link::replaceSymlink(m_link, m_pty->slavePath(), &err)) return false;
    m_pending.clear();
    m_module.connectionStarted(m_pending);
    return true;
  }
  void unplug() { m_pty.reset(); }

 private:
  void pump() {
    std::string out;
    m_module.produce(static_cast<double>(m_clock.elapsed()) / 1000.0, out);
    if (!m_pty || !m_pty->readerConnected()) return;  // unplugged: those samples are lost
    m_pending += out;
    m_pty->writeSome(m_pending);
  }

  std::string m_link;
  link::VirtualModule m_module;
  std::unique_ptr<link::PtyServer> m_pty;
  std::string m_pending;
  QElapsedTimer m_clock;
  QTimer m_timer;
};

}  // namespace

class TstWindow : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void hasFiveDocksAndViewToggles();
  void demoProducesSamplesAndAGrowingTrack();
  void realFilesDrawAllThreeTracks_data();
  void realFilesDrawAllThreeTracks();
  void cursorIsSharedByEveryPlotAndTheFloorPlan();
  void badFileShowsABannerNotADialog();
  void livePtyShowsDataAndADisconnectShowsTheBanner();
  void connectionBarOffersTheProtocolsAndCommandsOfTheCli();
};

void TstWindow::hasFiveDocksAndViewToggles() {
  auto w = makeWindow();
  for (QDockWidget* d : w->docks()) QVERIFY(d->isVisible());
  w->docks()[1]->toggleViewAction()->trigger();
  QVERIFY(!w->docks()[1]->isVisible());
  w->docks()[3]->setFloating(true);
  w->resetLayout();
  for (QDockWidget* d : w->docks()) {
    QVERIFY(d->isVisible());
    QVERIFY(!d->isFloating());
  }
}

void TstWindow::demoProducesSamplesAndAGrowingTrack() {
  auto w = makeWindow();
  w->startDemo(100.0, 4.0);  // four times real time keeps the test short
  QTRY_VERIFY_WITH_TIMEOUT(w->status().samples > 300, 10000);
  QTRY_VERIFY_WITH_TIMEOUT(w->floorPlanPanel()->view()->trackPoints(2) > 5, 10000);
  const int before = w->floorPlanPanel()->view()->trackPoints(2);
  QTRY_VERIFY_WITH_TIMEOUT(w->floorPlanPanel()->view()->trackPoints(2) > before + 20, 10000);
  QVERIFY(w->status().connected);
  QVERIFY(w->status().rateHz > 50);
  QVERIFY(w->rawPanel()->chart(0)->pointCount(0) > 10);
  QVERIFY(!w->walk()->truth.empty());  // the demo knows where its virtual walker went
  QTRY_VERIFY_WITH_TIMEOUT(w->errorsPanel()->eastChart()->pointCount(2) > 10, 5000);
  QVERIFY(!w->banner()->isVisible());
}

void TstWindow::realFilesDrawAllThreeTracks_data() {
  QTest::addColumn<QString>("path");
  QTest::addColumn<bool>("truth");
  QTest::newRow("xio short") << kData + "/xio-gait-tracking/short_walk.csv" << false;
  QTest::newRow("xio long") << kData + "/xio-gait-tracking/long_walk.csv" << false;
  QTest::newRow("ucr left") << kData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv" << true;
  QTest::newRow("ucr right") << kData + "/ucr-constrained-zupt-fgo/imuMeasRight.csv" << true;
}

void TstWindow::realFilesDrawAllThreeTracks() {
  QFETCH(QString, path);
  QFETCH(bool, truth);
  auto w = makeWindow();
  QSignalSpy loaded(w.get(), &MainWindow::loadFinished);
  w->openFile(path);
  QVERIFY(loaded.wait(60000));
  QVERIFY2(loaded.at(0).at(0).toBool(), qPrintable(loaded.at(0).at(1).toString()));
  w->refreshNow();
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    QVERIFY2(w->floorPlanPanel()->view()->trackPoints(e) > 20, qPrintable(path));
  }
  QVERIFY(w->rawPanel()->chart(0)->pointCount(0) > 100);
  QVERIFY(w->zuptPanel()->accChart()->pointCount(0) > 100);
  QVERIFY(w->run()->stances.size() > 5);
  QCOMPARE(w->status().mode, app::WorkerStatus::Mode::Replay);
  QCOMPARE(!w->walk()->truth.empty(), truth);
  if (truth) {
    QVERIFY(w->errorsPanel()->eastChart()->pointCount(2) > 100);
    QVERIFY(w->errorsPanel()->table()->item(1, 2)->text().toDouble() > 0.0);  // OEKF east RMSE
  }
}

void TstWindow::cursorIsSharedByEveryPlotAndTheFloorPlan() {
  auto w = makeWindow();
  QSignalSpy loaded(w.get(), &MainWindow::loadFinished);
  w->openFile(kData + "/ucr-constrained-zupt-fgo/imuMeasLeft.csv");
  QVERIFY(loaded.wait(60000));
  w->refreshNow();
  // A click in the middle of the accelerometer plot moves every cursor there.
  TimeChart* acc = w->rawPanel()->chart(0);
  const QRectF plot = acc->chart()->plotArea();
  const QPoint click = acc->mapFromScene(plot.center());
  QTest::mouseClick(acc->viewport(), Qt::LeftButton, {}, click);
  const double t = w->cursorTime();
  const auto range = acc->timeRange();
  QVERIFY(std::abs(t - 0.5 * (range.x() + range.y())) < 0.05 * (range.y() - range.x()));
  QCOMPARE(w->attitudePanel()->chart()->cursorTime(), t);
  QCOMPARE(w->zuptPanel()->accChart()->cursorTime(), t);
  QCOMPARE(w->errorsPanel()->eastChart()->cursorTime(), t);
  QCOMPARE(w->rawPanel()->chart(2)->cursorTime(), t);
  const app::EpochRec& e = w->run()->epochs[w->viewState().epochAt(t)];
  const QPointF marker = w->floorPlanPanel()->view()->markerPosition(2);
  QCOMPARE(marker.x(), double(e.est[2].p[0]));
  QCOMPARE(marker.y(), double(e.est[2].p[1]));
  // The worker's playhead follows (the timeline shows it), and a later status keeps it.
  QTRY_VERIFY_WITH_TIMEOUT(std::abs(w->status().playhead - t) < 1e-9, 3000);
  QTest::qWait(200);
  QCOMPARE(w->cursorTime(), t);
  // Playing moves the cursor forward everywhere.
  w->host()->setSpeed(10.0);
  w->host()->play();
  QTRY_VERIFY_WITH_TIMEOUT(w->cursorTime() > t + 1.0, 5000);
  w->host()->pause();
  QTRY_VERIFY_WITH_TIMEOUT(w->zuptPanel()->accChart()->cursorTime() > t + 1.0, 2000);
}

void TstWindow::badFileShowsABannerNotADialog() {
  auto w = makeWindow();
  QTemporaryDir dir;
  const QString bad = dir.filePath("broken.csv");
  QFile f(bad);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write("this is not a walk\n1,2\n");
  f.close();
  QSignalSpy loaded(w.get(), &MainWindow::loadFinished);
  w->openFile(bad);
  QVERIFY(loaded.wait(10000));
  QVERIFY(!loaded.at(0).at(0).toBool());
  QTRY_VERIFY(w->banner()->isVisible());
  QVERIFY(w->banner()->text().contains("broken.csv"));
  QVERIFY(QApplication::activeModalWidget() == nullptr);
  // The window keeps working: a good file opens afterwards.
  w->openFile(kData + "/xio-gait-tracking/short_walk.csv");
  QVERIFY(loaded.wait(60000));
  QVERIFY(loaded.at(1).at(0).toBool());
}

void TstWindow::livePtyShowsDataAndADisconnectShowsTheBanner() {
  QTemporaryDir dir;
  const std::string port = dir.filePath("footmodule").toStdString();
  PtyModule module(port);
  QVERIFY(module.plugIn());
  auto w = makeWindow();
  w->connectPort(QString::fromStdString(port), 921600);
  QTRY_VERIFY_WITH_TIMEOUT(w->status().connected, 5000);
  QTRY_VERIFY_WITH_TIMEOUT(w->status().samples > 150, 8000);
  QTRY_VERIFY_WITH_TIMEOUT(w->rawPanel()->chart(0)->pointCount(2) > 50, 3000);
  QTRY_VERIFY_WITH_TIMEOUT(w->floorPlanPanel()->view()->trackPoints(2) > 2, 8000);
  QCOMPARE(w->status().counters.crcErrors, quint64(0));

  module.unplug();  // the cable is pulled
  QTRY_VERIFY_WITH_TIMEOUT(w->banner()->isVisible(), 3000);
  QCOMPARE(w->banner()->kind(), app::Notice::Kind::Disconnected);
  QVERIFY(w->banner()->reconnectOffered());
  QVERIFY(QApplication::activeModalWidget() == nullptr);
  // The banner comes from the link's signal, the status from the worker's
  // next 33 ms publication: either may arrive first.
  QTRY_VERIFY_WITH_TIMEOUT(!w->status().connected, 2000);
  const quint64 kept = w->status().samples;
  QVERIFY(kept > 150);  // nothing received is lost

  QVERIFY(module.plugIn());  // and comes back behind the same path
  QTRY_VERIFY_WITH_TIMEOUT(w->status().connected, 5000);
  QTRY_VERIFY_WITH_TIMEOUT(w->status().samples > kept + 50, 5000);
  // The disconnect banner goes; the outage is a gap in the data, which the
  // navigation holds over (issue 12) and says so in a banner of its own.
  QTRY_VERIFY_WITH_TIMEOUT(
      !w->banner()->isVisible() || w->banner()->kind() != app::Notice::Kind::Disconnected, 6000);
  QVERIFY(w->status().counters.lostSamples > 0);  // the gap is counted, not invented
  QTRY_VERIFY_WITH_TIMEOUT(w->status().nav.gaps >= 1, 3000);
  // The status carries the link session's counters line, the hang-up counted.
  QTRY_VERIFY_WITH_TIMEOUT(w->status().countersLine.contains(" disconnects=1"), 3000);
  QVERIFY2(w->status().countersLine.startsWith("encoding=binary bytes="),
           qPrintable(w->status().countersLine));
  QVERIFY2(w->status().countersLine.contains(" crc_errors=0 "),
           qPrintable(w->status().countersLine));
}

void TstWindow::connectionBarOffersTheProtocolsAndCommandsOfTheCli() {
  auto w = makeWindow();
  ConnectionBar* bar = w->connectionBar();
  auto* protocol = bar->findChild<QComboBox*>(QStringLiteral("encoding"));
  auto* commands = bar->findChild<QToolButton*>(QStringLiteral("hostCommands"));
  auto* info = bar->findChild<QAction*>(QStringLiteral("requestInfo"));
  auto* start = bar->findChild<QAction*>(QStringLiteral("sendStart"));
  QVERIFY(protocol && commands && info && start);
  bar->selectPort(QStringLiteral("/dev/ttyUSB7"));
  // Auto: FNB1 or an x-IMU3 told by the stream, no command unless asked for.
  protocol->setCurrentIndex(protocol->findData(QStringLiteral("auto")));
  app::SourceSpec s = bar->spec();
  QCOMPARE(s.kind, app::SourceSpec::Kind::Serial);
  QVERIFY(s.protocol == link::LinkProtocol::Fnb1);
  QVERIFY(!s.startRateHz && !s.requestInfo);
  QVERIFY(commands->isEnabled() && info->isEnabled() && start->isEnabled());
  info->setChecked(true);
  start->setChecked(true);
  s = bar->spec();  // footnav-cli --request-info --start-rate 0
  QVERIFY(s.requestInfo);
  QCOMPARE(s.startRateHz, std::optional<std::uint16_t>(0));
  // x-IMU3 forced (the CLI's --protocol x-imu3): no FNB1 commands.
  protocol->setCurrentIndex(protocol->findData(QStringLiteral("x-imu3")));
  s = bar->spec();
  QVERIFY(s.protocol == link::LinkProtocol::XImu3);
  QVERIFY(s.encoding == io::Encoding::XImu3);
  QVERIFY(!s.requestInfo && !s.startRateHz);
  // The menu stays (its Link settings are the x-IMU3's too); FNB1's commands are off.
  QVERIFY(commands->isEnabled());
  QVERIFY(!info->isEnabled() && !start->isEnabled());
  // OpenShoe (--protocol openshoe --start-rate 0 [--lossless]): started on connect.
  protocol->setCurrentIndex(protocol->findData(QStringLiteral("openshoe")));
  s = bar->spec();
  QVERIFY(s.protocol == link::LinkProtocol::OpenShoe);
  QVERIFY(!s.openShoeLossless && !s.requestInfo);
  QCOMPARE(s.startRateHz, std::optional<std::uint16_t>(0));
  protocol->setCurrentIndex(protocol->findData(QStringLiteral("openshoe-lossless")));
  s = bar->spec();
  QVERIFY(s.protocol == link::LinkProtocol::OpenShoe && s.openShoeLossless);
  QCOMPARE(s.startRateHz, std::optional<std::uint16_t>(0));
  const link::SerialSettings serial = link::serialSettings(s.port, s.baud, s);
  QVERIFY(serial.protocol == link::LinkProtocol::OpenShoe && serial.openShoeLossless);
  QCOMPARE(serial.startRateHz, std::optional<std::uint16_t>(0));
  QCOMPARE(serial.port, QStringLiteral("/dev/ttyUSB7"));
}

QTEST_MAIN(TstWindow)
#include "tst_window.moc"
