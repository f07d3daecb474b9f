// The window on a real desk (issue 15): it fits a 1024x600 screen, a banner
// takes room inside the window and never grows it, stale banners go, the
// Source box takes a typed path and remembers it.
#include "ui/banner.hpp"
#include "ui/connection_bar.hpp"
#include "ui/main_window.hpp"

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QToolBar>

using namespace footnav;
using namespace footnav::ui;

namespace {
QList<link::PortInfo> noPorts() { return {}; }
}  // namespace

class TestWindowDesk : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings(QStringLiteral("footnav"), QStringLiteral("footnav")).clear();
  }

  void minimumSizeFitsSmallScreens() {
    MainWindow w(app::defaultSourceFactory(), noPorts);
    w.show();
    const QSize min = w.minimumSizeHint().expandedTo(w.minimumSize());
    qInfo() << "minimum size" << min;
    for (QDockWidget* d : w.docks()) qInfo() << d->objectName() << d->minimumSizeHint();
    QVERIFY2(min.width() <= 1024 && min.height() <= 600,
             qPrintable(QStringLiteral("%1x%2").arg(min.width()).arg(min.height())));
  }

  void opensInsideTheScreen() {
    MainWindow w(app::defaultSourceFactory(), noPorts);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // (the offscreen platform draws a 1 px frame around the client area)
    const QRect avail = w.screen()->availableGeometry().adjusted(-1, -1, 1, 1);
    QVERIFY2(avail.contains(w.geometry()), qPrintable(QStringLiteral("%1,%2 %3x%4 in %5x%6")
                                                          .arg(w.x())
                                                          .arg(w.y())
                                                          .arg(w.width())
                                                          .arg(w.height())
                                                          .arg(avail.width())
                                                          .arg(avail.height())));
  }

  void restoresWhereItWas() {
    const QRect avail = QGuiApplication::primaryScreen()->availableGeometry();
    const QRect placed(avail.left() + 10, avail.top() + 30, 700, 500);
    {
      MainWindow w(app::defaultSourceFactory(), noPorts);
      w.show();
      w.setGeometry(placed);
      QTRY_COMPARE(w.geometry(), placed);
      w.close();
    }
    for (int start = 0; start < 3; ++start) {  // no creeping over several starts
      MainWindow w(app::defaultSourceFactory(), noPorts);
      w.restoreLayout();
      w.show();
      QVERIFY(QTest::qWaitForWindowExposed(&w));
      QCOMPARE(w.geometry(), placed);
      w.close();
    }
    // Saved larger than this screen: it comes back inside it.
    QSettings(QStringLiteral("footnav"), QStringLiteral("footnav"))
        .setValue(QStringLiteral("window/clientRect"), QRect(-50, 200, 4000, 3000));
    MainWindow w(app::defaultSourceFactory(), noPorts);
    w.restoreLayout();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // (the offscreen platform's frame, 2 px a side, may stick out)
    const QRect g = w.frameGeometry();
    QVERIFY2(
        avail.adjusted(-4, -4, 4, 4).contains(g),
        qPrintable(
            QStringLiteral("%1,%2 %3x%4").arg(g.x()).arg(g.y()).arg(g.width()).arg(g.height())));
  }

  void bannerTakesRoomInsideTheWindow() {
    MainWindow w(app::defaultSourceFactory(), noPorts);
    w.show();
    w.setGeometry(
        QRect(QPoint(0, 0), QSize(1024, 600).boundedTo(w.screen()->availableGeometry().size())));
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QSize before = w.size();
    auto* bar = w.banner()->parentWidget();
    QVERIFY(bar->isHidden());
    app::Notice n;
    n.level = app::Notice::Level::Warning;
    n.text = QStringLiteral(
        "A long warning that takes a line of its own on a small screen, "
        "twice as long as the window is wide, so that it has to wrap; "
        "a banner in a toolbar that grew the window did it with this.");
    for (int i = 0; i < 3; ++i) {
      w.banner()->show(n);
      QTest::qWait(50);
      QCOMPARE(w.size(), before);
    }
    QVERIFY(bar->isVisible());
    QVERIFY(w.banner()->height() > 0);
    w.banner()->dismiss();
    QTest::qWait(50);
    QVERIFY(bar->isHidden());
    QCOMPARE(w.size(), before);
    // Reset layout with no message: no empty banner strip.
    w.resetLayout();
    QTest::qWait(50);
    QVERIFY(bar->isHidden());
    // A banner about one walk goes when the next walk is opened.
    w.banner()->show(n);
    QVERIFY(bar->isVisible());
    QSignalSpy loaded(&w, &MainWindow::loadFinished);
    w.openFile(QStringLiteral(FOOTNAV_TEST_DATA) + QStringLiteral("/vectors/text.csv"));
    QVERIFY(loaded.count() > 0 || loaded.wait(30000));
    QVERIFY2(!w.banner()->isActive() || w.banner()->text() != n.text,
             qPrintable(w.banner()->text()));
  }

  void sourceBoxTakesATypedPath() {
    QTemporaryDir dir;
    QVERIFY(QFile::link(QStringLiteral("/dev/null"),
                        dir.filePath(QStringLiteral("usb-Foot_FM9_0042-if00"))));
    ConnectionBar bar(noPorts);
    bar.setByIdDir(dir.path());
    QComboBox* box = bar.sourceBox();
    QVERIFY(box->isEditable());
    // The by-id name is listed, as its path.
    QVERIFY(box->findData(dir.filePath(QStringLiteral("usb-Foot_FM9_0042-if00"))) >= 0);
    // A typed path is what Connect uses, and is offered again afterwards.
    box->lineEdit()->setText(QStringLiteral("/dev/footmodule"));
    QCOMPARE(bar.spec().kind, app::SourceSpec::Kind::Serial);
    QCOMPARE(bar.spec().port, QStringLiteral("/dev/footmodule"));
    bar.refreshPorts();  // a hot-plug poll while typing keeps the text
    QCOMPARE(box->currentText(), QStringLiteral("/dev/footmodule"));
    QSignalSpy connectSpy(&bar, &ConnectionBar::connectRequested);
    bar.connectButton()->click();
    QCOMPARE(connectSpy.count(), 1);
    QVERIFY(ConnectionBar::rememberedPorts().contains(QStringLiteral("/dev/footmodule")));
    ConnectionBar next(noPorts);
    QVERIFY(next.sourceBox()->findData(QStringLiteral("/dev/footmodule")) >= 0);
    QCOMPARE(next.spec().kind, app::SourceSpec::Kind::Demo);  // the demo stays the default
    bar.selectDemo();
    QCOMPARE(bar.spec().kind, app::SourceSpec::Kind::Demo);
  }
};

QTEST_MAIN(TestWindowDesk)
#include "tst_window_desk.moc"
