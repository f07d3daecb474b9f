// The connection bar's "Link settings" (issue 13: the window gets every host
// command the CLI link has): the start rate and the x-IMU3 settings set in the
// dialog end up in the SourceSpec the bar builds, survive a restart (a new
// AppSettings and a new bar read them), and Cancel or Escape changes nothing.
#include "ui/connection_bar.hpp"
#include "ui/link_settings_dialog.hpp"
#include "window_test_util.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QMenu>
#include <QPointer>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <memory>

using namespace footnav;
using namespace footnav::ui;

namespace {

QList<link::PortInfo> noPorts() { return {}; }

void choose(QComboBox* box, const QVariant& data) {
  QVERIFY(box != nullptr);
  const int i = box->findData(data);
  QVERIFY2(i >= 0, qPrintable(data.toString()));
  box->setCurrentIndex(i);
}

}  // namespace

class TstLinkSettings : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    testing::useSettingsIn(m_settingsDir.path());
    QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")).clear();
  }
  void init() { app::AppSettings().setLinkSettings(app::LinkSettings{}); }

  void defaultsAreTheCliDefaults();
  void dialogValuesReachTheSpecAndSurviveARestart();
  void cancelAndEscapeChangeNothing();

 private:
  /// Opens the dialog from the Commands menu, as a user does.
  static LinkSettingsDialog* openFromMenu(ConnectionBar& bar) {
    auto* action = bar.findChild<QAction*>(QStringLiteral("linkSettings"));
    if (action == nullptr || action->text() != QStringLiteral("Link settings…")) return nullptr;
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);  // a closed one
    action->trigger();
    const auto open = bar.findChildren<LinkSettingsDialog*>();
    return open.size() == 1 ? open.front() : nullptr;
  }

  QTemporaryDir m_settingsDir;
};

void TstLinkSettings::defaultsAreTheCliDefaults() {
  // Nothing saved: footnav-cli live's defaults (400 Hz, 20 Hz, binary, set, 24 g).
  const app::LinkSettings s = app::AppSettings().linkSettings();
  QCOMPARE(int(s.startRateHz), 0);
  QCOMPARE(s.xImu3.inertialHz, 400);
  QCOMPARE(s.xImu3.magnetometerHz, 20);
  QVERIFY(s.xImu3.binary && s.xImu3.configure);
  QCOMPARE(s.xImu3.accelRangeG, 24.0);
  LinkSettingsDialog dlg(s);
  QCOMPARE(dlg.findChild<QComboBox*>(QStringLiteral("ximu3Rate"))->currentData().toInt(), 400);
  QCOMPARE(dlg.findChild<QComboBox*>(QStringLiteral("ximu3MagRate"))->currentData().toInt(), 20);
  QCOMPARE(dlg.findChild<QSpinBox*>(QStringLiteral("startRate"))->maximum(), 65535);
  QCOMPARE(dlg.findChild<QLabel*>(QStringLiteral("appliesNote"))->text(),
           QStringLiteral("Applies at the next connect."));
  QVERIFY(dlg.settings() == s);
  // Only the rates XImu3Settings::validate takes are offered.
  auto* rates = dlg.findChild<QComboBox*>(QStringLiteral("ximu3Rate"));
  for (int i = 0; i < rates->count(); ++i) {
    link::XImu3Settings x;
    x.inertialHz = rates->itemData(i).toInt();
    QVERIFY2(x.validate().isEmpty(), qPrintable(rates->itemText(i)));
  }
  QCOMPARE(rates->count(), 16);  // 15 divisors and "leave as it is"
  // A value edited by hand that the CLI would refuse is not sent to a device.
  QSettings(QStringLiteral("footnav"), QStringLiteral("footnav"))
      .setValue(QStringLiteral("link/ximu3/inertialHz"), 300);
  QCOMPARE(app::AppSettings().linkSettings().xImu3.inertialHz, 400);
}

void TstLinkSettings::dialogValuesReachTheSpecAndSurviveARestart() {
  auto bar = std::make_unique<ConnectionBar>(noPorts);
  bar->selectPort(QStringLiteral("/dev/ttyUSB3"));
  auto* encoding = bar->findChild<QComboBox*>(QStringLiteral("encoding"));
  auto* start = bar->findChild<QAction*>(QStringLiteral("sendStart"));
  QVERIFY(encoding && start);
  LinkSettingsDialog* dlg = openFromMenu(*bar);
  QVERIFY(dlg != nullptr);
  QVERIFY(dlg->isVisible());
  dlg->findChild<QSpinBox*>(QStringLiteral("startRate"))->setValue(250);
  choose(dlg->findChild<QComboBox*>(QStringLiteral("ximu3Rate")), 100);
  choose(dlg->findChild<QComboBox*>(QStringLiteral("ximu3MagRate")), 5);
  choose(dlg->findChild<QComboBox*>(QStringLiteral("ximu3Form")), false);  // ASCII
  choose(dlg->findChild<QComboBox*>(QStringLiteral("accelRange")), 16.0);
  // FOOTNAV_SHOT=FILE.png saves the dialog as filled in, to look at.
  if (qEnvironmentVariableIsSet("FOOTNAV_SHOT"))
    dlg->grab().save(qEnvironmentVariable("FOOTNAV_SHOT"));
  dlg->accept();

  // FNB1 with the start command: footnav-cli --start-rate 250.
  choose(encoding, QStringLiteral("binary"));
  start->setChecked(true);
  QCOMPARE(start->text(), QStringLiteral("Start streaming at 250 Hz (stop on disconnect)"));
  app::SourceSpec s = bar->spec();
  QCOMPARE(s.startRateHz, std::optional<std::uint16_t>(250));
  const link::SerialSettings serial = link::serialSettings(s.port, s.baud, s);
  QCOMPARE(serial.startRateHz, std::optional<std::uint16_t>(250));
  // x-IMU3 forced: --ximu3-rate 100 --ximu3-mag-rate 5 --ximu3-form ascii --accel-range 16.
  choose(encoding, QStringLiteral("x-imu3"));
  s = bar->spec();
  QVERIFY(s.protocol == link::LinkProtocol::XImu3);
  QVERIFY(!s.startRateHz);  // no FNB1 command to an x-IMU3
  QCOMPARE(s.xImu3.inertialHz, 100);
  QCOMPARE(s.xImu3.magnetometerHz, 5);
  QVERIFY(!s.xImu3.binary);
  QVERIFY(s.xImu3.configure);
  QCOMPARE(s.xImu3.accelRangeG, 16.0);
  QCOMPARE(s.xImu3.decoderOptions().accelRangeG, 16.0);
  // The commands the session sends the device: the rates as divisors, ASCII.
  const auto commands = link::xImu3StartupCommands(s.xImu3);
  QStringList sent;
  for (const auto& c : commands) sent << QString::fromLatin1(c.bytes()).trimmed();
  QVERIFY2(sent.contains(QStringLiteral("{\"inertial_message_rate_divisor\":4}")),
           qPrintable(sent.join(' ')));
  QVERIFY2(sent.contains(QStringLiteral("{\"magnetometer_message_rate_divisor\":4}")),
           qPrintable(sent.join(' ')));
  // Auto finds an x-IMU3 by the stream: the same settings go with it.
  choose(encoding, QStringLiteral("auto"));
  QCOMPARE(bar->spec().xImu3.inertialHz, 100);

  // Keep the device's settings (--ximu3-keep-settings): the rate fields are off.
  dlg = openFromMenu(*bar);
  QVERIFY(dlg != nullptr);
  auto* keep = dlg->findChild<QCheckBox*>(QStringLiteral("ximu3KeepSettings"));
  QCOMPARE(dlg->findChild<QSpinBox*>(QStringLiteral("startRate"))->value(), 250);  // as kept
  keep->setChecked(true);
  QVERIFY(!dlg->findChild<QComboBox*>(QStringLiteral("ximu3Rate"))->isEnabled());
  dlg->accept();
  QVERIFY(!bar->spec().xImu3.configure);

  // A restart: a new AppSettings and a new bar read what was kept.
  bar.reset();
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  const app::LinkSettings saved = app::AppSettings().linkSettings();
  QCOMPARE(int(saved.startRateHz), 250);
  QCOMPARE(saved.xImu3.inertialHz, 100);
  QCOMPARE(saved.xImu3.magnetometerHz, 5);
  QVERIFY(!saved.xImu3.binary && !saved.xImu3.configure);
  QCOMPARE(saved.xImu3.accelRangeG, 16.0);
  ConnectionBar again(noPorts);
  again.selectPort(QStringLiteral("/dev/ttyUSB3"));
  QVERIFY(again.linkSettings() == saved);
  again.findChild<QComboBox*>(QStringLiteral("encoding"))->setCurrentIndex(0);
  again.findChild<QAction*>(QStringLiteral("sendStart"))->setChecked(true);
  s = again.spec();
  QCOMPARE(s.startRateHz, std::optional<std::uint16_t>(250));
  QCOMPARE(s.xImu3.magnetometerHz, 5);
  QCOMPARE(s.xImu3.accelRangeG, 16.0);
}

void TstLinkSettings::cancelAndEscapeChangeNothing() {
  app::LinkSettings before;
  before.startRateHz = 500;
  before.xImu3.inertialHz = 200;
  app::AppSettings().setLinkSettings(before);
  ConnectionBar bar(noPorts);
  QVERIFY(bar.linkSettings() == before);
  LinkSettingsDialog* dlg = openFromMenu(bar);
  QVERIFY(dlg != nullptr);
  dlg->findChild<QSpinBox*>(QStringLiteral("startRate"))->setValue(1000);
  choose(dlg->findChild<QComboBox*>(QStringLiteral("ximu3Rate")), 50);
  dlg->reject();  // Cancel
  QVERIFY(bar.linkSettings() == before);
  QVERIFY(app::AppSettings().linkSettings() == before);
  bar.findChild<QAction*>(QStringLiteral("sendStart"))->setChecked(true);
  bar.selectPort(QStringLiteral("/dev/ttyUSB3"));
  QCOMPARE(bar.spec().startRateHz, std::optional<std::uint16_t>(500));
  QCOMPARE(bar.spec().xImu3.inertialHz, 200);

  // Escape closes it, the same as Cancel.
  dlg = openFromMenu(bar);
  QVERIFY(dlg != nullptr);
  QPointer<LinkSettingsDialog> guard(dlg);
  choose(dlg->findChild<QComboBox*>(QStringLiteral("accelRange")), 16.0);
  QTest::keyClick(dlg, Qt::Key_Escape);
  QVERIFY(!dlg->isVisible());
  QCOMPARE(dlg->result(), int(QDialog::Rejected));
  QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
  QVERIFY(guard.isNull());  // made on demand, gone when closed
  QVERIFY(bar.linkSettings() == before);
  QVERIFY(app::AppSettings().linkSettings() == before);
}

QTEST_MAIN(TstLinkSettings)
#include "tst_link_settings.moc"
