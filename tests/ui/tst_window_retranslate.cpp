// Issue 15, "A language change applies at once (live retranslation)": a
// language installed the way the settings dialog's change does it
// (installTranslations, then Qt's LanguageChange) re-sets the texts of the
// connection bar, the timeline, the floor plan's toolbar, the floor plan's
// tooltip and the banner's buttons in place, while what they show survives:
// a typed source, the baud and encoding, the replay speed and scrub
// position, the toggles, the zoom, the enabled states. Texts that follow the
// state (Disconnect, the recording time) are derived from it again. The
// window says nothing about a restart. Back to English, the English texts
// return. Offscreen; settings in a temporary folder. FOOTNAV_SHOT=FILE.png
// saves the window just after the switch to zh_CN (and FILE-en.png before).
#include "ui/banner.hpp"
#include "ui/connection_bar.hpp"
#include "ui/floor_plan_panel.hpp"
#include "ui/i18n.hpp"
#include "ui/main_window.hpp"
#include "ui/settings_dialog.hpp"
#include "ui/timeline_bar.hpp"
#include "window_test_util.hpp"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QWheelEvent>

#include <functional>
#include <memory>
#include <vector>

using namespace footnav;
using namespace footnav::ui;
using namespace footnav::ui::testing;

namespace {

const QString kWalk = QStringLiteral(FOOTNAV_TEST_DATA "/xio-gait-tracking/short_walk.csv");

/// Switches the application's language as SettingsDialog::languageChanged ->
/// MainWindow::onLanguageChanged does (without saving it).
bool switchTo(const char* code) {
  return installTranslations(*QCoreApplication::instance(), QString::fromLatin1(code));
}

/// A text a widget shows, and the message it is the translation of.
struct Shown {
  QString what;
  std::function<QString()> get;
  const char* context;
  const char* source;
  QString arg;  ///< for a source with %1
  [[nodiscard]] QString expected() const {
    const QString t = QCoreApplication::translate(context, source);
    return arg.isEmpty() ? t : t.arg(arg);
  }
  [[nodiscard]] QString english() const {
    const QString t = QString::fromUtf8(source);
    return arg.isEmpty() ? t : t.arg(arg);
  }
};

template <typename W>
W* childWithText(QWidget* parent, const QString& text) {
  for (W* w : parent->findChildren<W*>()) {
    if (w->text() == text) return w;
  }
  return nullptr;
}

constexpr const char* kConn = "footnav::ui::ConnectionBar";
constexpr const char* kTime = "footnav::ui::TimelineBar";
constexpr const char* kFloor = "footnav::ui::FloorPlanPanel";

/// Every text the three bars (and the banner's buttons) own, found while the
/// window is in English.
std::vector<Shown> ownTexts(MainWindow& w) {
  ConnectionBar* conn = w.connectionBar();
  TimelineBar* time = w.timeline();
  FloorPlanPanel* floor = w.floorPlanPanel();
  QLabel* source = childWithText<QLabel>(conn, QStringLiteral(" Source "));
  QLabel* baud = childWithText<QLabel>(conn, QStringLiteral("  Baud "));
  QLabel* encodingLabel = childWithText<QLabel>(conn, QStringLiteral("  Encoding "));
  auto* encoding = conn->findChild<QComboBox*>(QStringLiteral("encoding"));
  auto* speed = time->findChild<QComboBox*>(QStringLiteral("speed"));
  auto* live = time->findChild<QToolButton*>(QStringLiteral("followLive"));
  QCheckBox* truth = childWithText<QCheckBox>(floor, QStringLiteral("Truth"));
  QCheckBox* footfalls = childWithText<QCheckBox>(floor, QStringLiteral("Footfalls"));
  QCheckBox* plan = childWithText<QCheckBox>(floor, QStringLiteral("Plan"));
  auto* follow = floor->findChild<QToolButton*>(QStringLiteral("follow"));
  auto* fit = floor->findChild<QToolButton*>(QStringLiteral("fit"));
  auto* dismiss = floor->findChild<QToolButton*>(QStringLiteral("dismissBefore"));
  QPushButton* reconnect = childWithText<QPushButton>(w.banner(), QStringLiteral("Reconnect"));
  QPushButton* close = childWithText<QPushButton>(w.banner(), QStringLiteral("Dismiss"));
  for (QObject* o :
       std::initializer_list<QObject*>{source, baud, encodingLabel, encoding, speed, live, truth,
                                       footfalls, plan, follow, fit, dismiss, reconnect, close}) {
    if (o == nullptr) return {};
  }
  return {
      {"connection bar title", [=] { return conn->windowTitle(); }, kConn, "Connection", {}},
      {"its View menu toggle",
       [=] { return conn->toggleViewAction()->text(); },
       kConn,
       "Connection",
       {}},
      {"source label", [=] { return source->text(); }, kConn, " Source ", {}},
      {"source placeholder",
       [=] { return conn->sourceBox()->lineEdit()->placeholderText(); },
       kConn,
       "a port or a path, e.g. /dev/footmodule",
       {}},
      {"baud label", [=] { return baud->text(); }, kConn, "  Baud ", {}},
      {"encoding label", [=] { return encodingLabel->text(); }, kConn, "  Encoding ", {}},
      {"encoding Auto", [=] { return encoding->itemText(0); }, kConn, "Auto", {}},
      {"encoding Text lines", [=] { return encoding->itemText(2); }, kConn, "Text lines", {}},
      {"Record", [=] { return conn->recordButton()->text(); }, kConn, "Record", {}},
      {"Record tooltip",
       [=] { return conn->recordButton()->toolTip(); },
       kConn,
       "Record the live link: samples as a footnav CSV log and the raw bytes",
       {}},
      {"timeline title", [=] { return time->windowTitle(); }, kTime, "Timeline", {}},
      {"play tooltip",
       [=] { return time->playButton()->toolTip(); },
       kTime,
       "Play / pause the replay (Space)",
       {}},
      {"speed Max", [=] { return speed->itemText(speed->count() - 1); }, kTime, "Max", {}},
      {"speed tooltip",
       [=] { return speed->toolTip(); },
       kTime,
       "Replay speed; Max shows the whole walk at once",
       {}},
      {"slider tooltip",
       [=] { return time->slider()->toolTip(); },
       kTime,
       "Scrub through the walk",
       {}},
      {"Live", [=] { return live->text(); }, kTime, "● Live", {}},
      {"Live tooltip", [=] { return live->toolTip(); }, kTime, "Follow the newest sample", {}},
      {"OEKF toggle tooltip", [=] { return floor->trackToggle(2)->toolTip(); }, kFloor,
       "Show the %1 track", QStringLiteral("OEKF")},
      {"Truth", [=] { return truth->text(); }, kFloor, "Truth", {}},
      {"Footfalls", [=] { return footfalls->text(); }, kFloor, "Footfalls", {}},
      {"Plan", [=] { return plan->text(); }, kFloor, "Plan", {}},
      {"Follow", [=] { return follow->text(); }, kFloor, "Follow", {}},
      {"Fit", [=] { return fit->text(); }, kFloor, "Fit", {}},
      {"Fit tooltip",
       [=] { return fit->toolTip(); },
       kFloor,
       "Show the whole walk (double-click the plan does the same)",
       {}},
      {"Dismiss before", [=] { return dismiss->text(); }, kFloor, "Dismiss before", {}},
      {"Map", [=] { return floor->mapToggle()->text(); }, kFloor, "Map", {}},
      {"Walls", [=] { return floor->wallsToggle()->text(); }, kFloor, "Walls", {}},
      {"threshold prefix", [=] { return floor->wallThreshold()->prefix(); }, kFloor, "below ", {}},
      {"Set start", [=] { return floor->setStartButton()->text(); }, kFloor, "Set start", {}},
      {"plan tooltip",
       [=] { return floor->view()->toolTip(); },
       "footnav::ui::FloorPlanView",
       "Drag to pan, wheel to zoom, double-click to fit, click a track to move the cursor",
       {}},
      {"banner Reconnect",
       [=] { return reconnect->text(); },
       "footnav::ui::Banner",
       "Reconnect",
       {}},
      {"banner Dismiss", [=] { return close->text(); }, "footnav::ui::Banner", "Dismiss", {}},
  };
}

/// Every text shows the translation of its message in the installed language.
bool showTheirTranslation(const std::vector<Shown>& texts, QString* wrong) {
  for (const Shown& s : texts) {
    if (s.get() != s.expected()) {
      *wrong = QStringLiteral("%1: \"%2\", not \"%3\"").arg(s.what, s.get(), s.expected());
      return false;
    }
  }
  return true;
}

/// What the bars hold that a language change must not touch.
struct State {
  QString sourceText;
  app::SourceSpec::Kind kind = app::SourceSpec::Kind::Demo;
  QString port;
  qint32 baud = 0;
  io::Encoding encodingSpec = io::Encoding::Auto;
  int encoding = -1;
  bool recordEnabled = false;
  bool playEnabled = false;
  int speedIndex = -1;
  double speed = 0;
  int slider = -1;
  QString time;
  std::vector<bool> checks;
  int threshold = 0;
  double scale = 0;
  QPointF center;
  bool operator==(const State&) const = default;
};

State stateOf(MainWindow& w) {
  State s;
  ConnectionBar* conn = w.connectionBar();
  s.sourceText = conn->sourceBox()->currentText();
  const app::SourceSpec spec = conn->spec();
  s.kind = spec.kind;
  s.port = spec.port;
  s.baud = spec.baud;
  s.encodingSpec = spec.encoding;
  s.encoding = conn->findChild<QComboBox*>(QStringLiteral("encoding"))->currentIndex();
  s.recordEnabled = conn->recordButton()->isEnabled();
  s.playEnabled = w.timeline()->playButton()->isEnabled();
  s.speedIndex = w.timeline()->findChild<QComboBox*>(QStringLiteral("speed"))->currentIndex();
  s.speed = w.timeline()->speed();
  s.slider = w.timeline()->slider()->value();
  s.time = w.timeline()->findChild<QLabel*>(QStringLiteral("cursorTime"))->text();
  FloorPlanPanel* floor = w.floorPlanPanel();
  for (QCheckBox* b : floor->findChildren<QCheckBox*>()) s.checks.push_back(b->isChecked());
  s.checks.push_back(floor->findChild<QToolButton*>(QStringLiteral("follow"))->isChecked());
  s.threshold = floor->wallThreshold()->value();
  s.scale = floor->view()->scale();
  s.center = floor->view()->center();
  return s;
}

QString describe(const State& s) {
  return QStringLiteral(
             "source \"%1\" (%2 %3 baud), encoding %4, record %5, play %6, speed %7 (%8), "
             "slider %9, time \"%10\", threshold %11, scale %12")
      .arg(s.sourceText, s.port)
      .arg(s.baud)
      .arg(s.encoding)
      .arg(s.recordEnabled)
      .arg(s.playEnabled)
      .arg(s.speedIndex)
      .arg(s.speed)
      .arg(s.slider)
      .arg(s.time)
      .arg(s.threshold)
      .arg(s.scale);
}

}  // namespace

class TstWindowRetranslate : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(m_settings.isValid());
    useSettingsIn(m_settings.path());
  }
  void cleanup() { switchTo("en"); }
  void barsChangeAtOnceAndKeepTheirState();
  void liveTextsFollowTheState();
  void sourceItemsKeepTheSelection();
  void settingsDialogsApplySwitchesTheBars();

 private:
  QTemporaryDir m_settings;
};

void TstWindowRetranslate::barsChangeAtOnceAndKeepTheirState() {
  QVERIFY(switchTo("en"));
  auto w = makeWindow();
  QVERIFY(loadWalk(*w, kWalk));
  ConnectionBar* conn = w->connectionBar();
  FloorPlanPanel* floor = w->floorPlanPanel();
  const std::vector<Shown> texts = ownTexts(*w);
  QVERIFY2(!texts.empty(), "a text of the bars was not found in English");
  QString wrong;
  QVERIFY2(showTheirTranslation(texts, &wrong), qPrintable(wrong));
  QCOMPARE(conn->connectButton()->text(), QStringLiteral("Connect"));

  // State the user made: a typed path (not in the list), baud, encoding,
  // speed, a scrub position, toggles, threshold and a zoom by the wheel.
  conn->sourceBox()->setEditText(QStringLiteral("/dev/pts/77"));
  conn->setBaud(115200);
  conn->findChild<QComboBox*>(QStringLiteral("encoding"))->setCurrentIndex(2);
  w->timeline()->findChild<QComboBox*>(QStringLiteral("speed"))->setCurrentIndex(4);
  const auto run = w->run();
  w->setCursorTime(0.5 * (run->epochs[0].t + run->epochs[run->epochs.size() - 1].t));
  floor->trackToggle(0)->setChecked(false);
  floor->wallsToggle()->setChecked(true);
  floor->setWallThreshold(90);
  FloorPlanView* view = floor->view();
  const QPointF at(view->width() / 2.0, view->height() / 2.0);
  QWheelEvent wheel(at, view->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  w->refreshNow();
  const State before = stateOf(*w);
  QCOMPARE(before.kind, app::SourceSpec::Kind::Serial);
  QCOMPARE(before.port, QStringLiteral("/dev/pts/77"));
  QCOMPARE(before.baud, 115200);
  QVERIFY(before.encodingSpec == io::Encoding::Text);
  QVERIFY(!before.recordEnabled);  // a replay: nothing to record
  QVERIFY(before.playEnabled);
  QCOMPARE(before.speed, 4.0);
  QVERIFY(before.slider > 0);
  const std::vector<bool> checks = before.checks;
  const int windowThreshold = w->wallThreshold();
  w->statusBar()->clearMessage();
  const QString shot = qEnvironmentVariable("FOOTNAV_SHOT");  // to look at them
  if (!shot.isEmpty()) w->grab().save(QString(shot).replace(QStringLiteral(".png"), "-en.png"));

  QVERIFY(switchTo("zh_CN"));
  QTRY_COMPARE(conn->connectButton()->text(), QStringLiteral("连接"));
  QVERIFY2(showTheirTranslation(texts, &wrong), qPrintable(wrong));
  for (const Shown& s : texts) {  // each of them is Chinese now, not the English kept
    QVERIFY2(s.get() != s.english(), qPrintable(s.what + QStringLiteral(": ") + s.get()));
  }
  // A few by their Chinese text (the .ts's), so a test of translate() against
  // itself cannot pass alone.
  QCOMPARE(conn->recordButton()->text(), QStringLiteral("录制"));
  QCOMPARE(w->timeline()->findChild<QToolButton*>(QStringLiteral("followLive"))->text(),
           QStringLiteral("● 实时"));
  QCOMPARE(floor->setStartButton()->text(), QStringLiteral("设置起点"));
  QCOMPARE(floor->wallThreshold()->prefix(), QStringLiteral("低于 "));
  QCOMPARE(w->timeline()->windowTitle(), QStringLiteral("时间轴"));
  // The state survived.
  const State after = stateOf(*w);
  QVERIFY2(after == before,
           qPrintable(describe(before) + QStringLiteral("\n  now ") + describe(after)));
  QCOMPARE(conn->sourceBox()->currentText(), QStringLiteral("/dev/pts/77"));
  QCOMPARE(floor->wallThreshold()->value(), 90);
  // The prefix change emitted no threshold change (the window's own is kept).
  QCOMPARE(w->wallThreshold(), windowThreshold);
  QVERIFY(!floor->trackToggle(0)->isChecked());
  QVERIFY(floor->wallsToggle()->isChecked());
  QVERIFY(!view->follow());
  // The position readout is made again in Chinese ("偏航" for yaw).
  bool yaw = false;
  for (QLabel* l : floor->findChildren<QLabel*>()) yaw = yaw || l->text().contains(u"偏航");
  QVERIFY(yaw);
  // Nothing about a restart (nor anything else) is said.
  QCOMPARE(w->statusBar()->currentMessage(), QString());
  if (!shot.isEmpty()) {
    QTest::qWait(300);  // the menu bar, made again, is laid out by then
    w->grab().save(shot);
  }

  QVERIFY(switchTo("en"));
  QTRY_COMPARE(conn->connectButton()->text(), QStringLiteral("Connect"));
  QVERIFY2(showTheirTranslation(texts, &wrong), qPrintable(wrong));
  for (const Shown& s : texts) QCOMPARE(s.get(), s.english());
  const State back = stateOf(*w);
  QVERIFY2(back == before,
           qPrintable(describe(before) + QStringLiteral("\n  now ") + describe(back)));
  QCOMPARE(checks, back.checks);
}

void TstWindowRetranslate::liveTextsFollowTheState() {
  QVERIFY(switchTo("en"));
  QTemporaryDir dir;
  auto w = makeWindow();
  w->setRecordingFolder(dir.filePath("rec"));
  w->startDemo(100.0, 1.0);
  ConnectionBar* conn = w->connectionBar();
  QTRY_VERIFY_WITH_TIMEOUT(conn->recordButton()->isEnabled(), 10000);
  QCOMPARE(conn->connectButton()->text(), QStringLiteral("Disconnect"));
  conn->recordButton()->click();
  QTRY_VERIFY_WITH_TIMEOUT(conn->recordingLabel()->text().contains(QStringLiteral("REC")), 5000);
  auto* live = w->timeline()->findChild<QToolButton*>(QStringLiteral("followLive"));
  QVERIFY(live->isVisibleTo(w->timeline()));
  const QString demo = conn->sourceBox()->currentText();
  QCOMPARE(demo, QStringLiteral("Demo: virtual module (office)"));

  QVERIFY(switchTo("zh_CN"));
  QTRY_COMPARE(conn->connectButton()->text(), QStringLiteral("断开"));  // still connected
  QVERIFY(conn->recordButton()->isEnabled());
  QVERIFY(conn->recordButton()->isChecked());
  QVERIFY(w->status().recording);
  // The recording time: made again from the last status in Chinese.
  QVERIFY2(conn->recordingLabel()->text().contains(u"录制"),
           qPrintable(conn->recordingLabel()->text()));
  QCOMPARE(live->text(), QStringLiteral("● 实时"));
  QVERIFY(live->isVisibleTo(w->timeline()));
  QCOMPARE(conn->sourceBox()->currentText(), QStringLiteral("演示：虚拟模块（办公室）"));
  QCOMPARE(conn->spec().kind, app::SourceSpec::Kind::Demo);
  // The status bar's source says "connected" in Chinese.
  const QString connected =
      QCoreApplication::translate("footnav::ui::MainWindow", "● Connected: %1").section(u'%', 0, 0);
  QVERIFY(connected != QStringLiteral("● Connected: "));
  bool sbConnected = false;
  for (QLabel* l : w->statusBar()->findChildren<QLabel*>()) {
    sbConnected = sbConnected || l->text().startsWith(connected);
  }
  QVERIFY2(sbConnected, qPrintable(connected));

  QVERIFY(switchTo("en"));
  QTRY_COMPARE(conn->connectButton()->text(), QStringLiteral("Disconnect"));
  QVERIFY(conn->recordingLabel()->text().contains(QStringLiteral("REC")));
  QCOMPARE(conn->sourceBox()->currentText(), demo);
  conn->recordButton()->click();  // stop
  QTRY_VERIFY_WITH_TIMEOUT(!w->status().recording, 5000);
  w->disconnectSource();
  QTRY_COMPARE_WITH_TIMEOUT(conn->connectButton()->text(), QStringLiteral("Connect"), 5000);
}

void TstWindowRetranslate::sourceItemsKeepTheSelection() {
  // The bar alone: a /dev/serial/by-id link selected keeps being the source
  // when its item's text changes language.
  QVERIFY(switchTo("en"));
  QTemporaryDir byId;
  const QString link = byId.filePath(QStringLiteral("usb-Foot_Module_0001-if00"));
  QVERIFY(QFile::link(QStringLiteral("/dev/null"), link));
  ConnectionBar bar(noPorts);
  bar.setByIdDir(byId.path());
  bar.selectPort(link);
  QCOMPARE(bar.sourceBox()->currentText(), link + QStringLiteral(" (→ null)"));
  QCOMPARE(bar.spec().port, link);

  QVERIFY(switchTo("zh_CN"));
  QTRY_COMPARE(bar.sourceBox()->currentText(), link + QStringLiteral("（→ null）"));
  QCOMPARE(bar.spec().kind, app::SourceSpec::Kind::Serial);
  QCOMPARE(bar.spec().port, link);
  const int demo = bar.sourceBox()->findData(QStringLiteral("demo:"));
  QCOMPARE(bar.sourceBox()->itemText(demo), QStringLiteral("演示：虚拟模块（办公室）"));

  QVERIFY(switchTo("en"));
  QTRY_COMPARE(bar.sourceBox()->currentText(), link + QStringLiteral(" (→ null)"));
  QCOMPARE(bar.spec().port, link);
  QCOMPARE(bar.sourceBox()->itemText(demo), QStringLiteral("Demo: virtual module (office)"));
}

void TstWindowRetranslate::settingsDialogsApplySwitchesTheBars() {
  // The whole path a user takes: Edit > Settings, the language, Apply.
  QVERIFY(switchTo("en"));
  auto w = makeWindow();  // no walk: Apply only saves the parameters
  ConnectionBar* conn = w->connectionBar();
  conn->sourceBox()->setEditText(QStringLiteral("/dev/footmodule"));
  SettingsDialog* dlg = w->openSettings();
  auto* language = dlg->findChild<QComboBox*>(QStringLiteral("language"));
  QVERIFY(language != nullptr);
  language->setCurrentIndex(language->findData(QStringLiteral("zh_CN")));
  QPushButton* apply = nullptr;
  for (QPushButton* b : dlg->findChildren<QPushButton*>()) {
    if (b->text().contains(QStringLiteral("Apply"))) apply = b;
  }
  QVERIFY(apply != nullptr);
  apply->click();
  QCOMPARE(installedLanguage(), QStringLiteral("zh_CN"));
  QCOMPARE(savedLanguage(), QStringLiteral("zh_CN"));
  QTRY_COMPARE(conn->connectButton()->text(), QStringLiteral("连接"));
  QCOMPARE(w->timeline()->windowTitle(), QStringLiteral("时间轴"));
  QCOMPARE(w->floorPlanPanel()->setStartButton()->text(), QStringLiteral("设置起点"));
  QCOMPARE(conn->sourceBox()->currentText(), QStringLiteral("/dev/footmodule"));
  // What Apply said about the parameters is not replaced by a note on the
  // language (it was said in English, and stays so).
  QCOMPARE(w->statusBar()->currentMessage(),
           QStringLiteral("Parameters saved; they apply to the next walk."));
  dlg->close();
  saveLanguage(QString());
}

QTEST_MAIN(TstWindowRetranslate)
#include "tst_window_retranslate.moc"
