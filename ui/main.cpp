// footnav: the ground-station window (issue 5). With no argument it opens on
// the built-in demo: the virtual foot module walking the seed paper's route.
//   footnav [FILE] [--demo] [--connect PORT] [--baud N] [--screenshot FILE.png]
//           [--screenshot-after SECONDS] [--quit-after SECONDS]
#include "ui/i18n.hpp"
#include "ui/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv) {
  // Software rendering everywhere (style.md: OpenGL is the first source of rendering bugs).
  QCoreApplication::setAttribute(Qt::AA_UseSoftwareOpenGL);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("footnav"));
  QApplication::setOrganizationName(QStringLiteral("footnav"));
  QApplication::setApplicationVersion(QStringLiteral(FOOTNAV_VERSION));
  QApplication::setDesktopFileName(QStringLiteral("io.github.footnav.Footnav"));

  // Before any widget exists, so every tr() of the window sees the language (issue 6).
  footnav::ui::installTranslations(app, footnav::ui::savedLanguage());

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QApplication::translate("main", "Ground station for foot-mounted inertial navigation."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"),
                               QApplication::translate("main", "Walk log or raw capture to open."),
                               QStringLiteral("[FILE]"));
  const QCommandLineOption demo(QStringLiteral("demo"),
                                QApplication::translate("main", "Open on the built-in demo."));
  const QCommandLineOption connectOpt(QStringLiteral("connect"),
                                      QApplication::translate("main", "Connect to a serial port."),
                                      QStringLiteral("PORT"));
  const QCommandLineOption baud(QStringLiteral("baud"),
                                QApplication::translate("main", "Baud rate for --connect."),
                                QStringLiteral("N"), QStringLiteral("921600"));
  const QCommandLineOption shot(QStringLiteral("screenshot"),
                                QApplication::translate("main", "Save a screenshot of the window."),
                                QStringLiteral("FILE.png"));
  const QCommandLineOption shotAfter(
      QStringLiteral("screenshot-after"),
      QApplication::translate("main", "Seconds before the screenshot (default 5)."),
      QStringLiteral("SECONDS"), QStringLiteral("5"));
  const QCommandLineOption quitAfter(
      QStringLiteral("quit-after"),
      QApplication::translate("main", "Quit after this many seconds."), QStringLiteral("SECONDS"));
  parser.addOptions({demo, connectOpt, baud, shot, shotAfter, quitAfter});
  parser.process(app);

  footnav::ui::MainWindow window;
  const bool scripted = parser.isSet(shot) || parser.isSet(quitAfter);
  if (!scripted) window.restoreLayout();  // documentation screenshots use the default layout
  window.show();

  const QStringList files = parser.positionalArguments();
  if (!files.isEmpty()) {
    window.openFile(files.first());
  } else if (parser.isSet(connectOpt)) {
    window.connectPort(parser.value(connectOpt), parser.value(baud).toInt());
  } else {
    window.startDemo();
  }

  int exitCode = 0;
  if (parser.isSet(shot)) {
    const QString path = parser.value(shot);
    const int ms = static_cast<int>(parser.value(shotAfter).toDouble() * 1000);
    QTimer::singleShot(ms, &window, [&window, path, &exitCode] {
      window.refreshNow();
      if (!window.grab().save(path)) {
        std::fprintf(stderr, "footnav: could not write the screenshot %s\n", qPrintable(path));
        exitCode = 1;
      }
    });
  }
  if (parser.isSet(quitAfter)) {
    const int ms = static_cast<int>(parser.value(quitAfter).toDouble() * 1000);
    QTimer::singleShot(ms, &app, [&window] {
      window.close();
      QApplication::quit();
    });
  }
  const int rc = QApplication::exec();
  return exitCode != 0 ? exitCode : rc;
}
