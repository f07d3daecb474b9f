// footnav: the ground-station window (issue 5). With no argument it opens on
// the built-in demo: the virtual foot module walking a generated office floor.
//   footnav [FILE] [--plan PLAN.png] [--demo] [--connect PORT] [--baud N]
//           [--screenshot FILE.png] [--screenshot-after SECONDS] [--quit-after SECONDS]
//   footnav FILE --export DIR [--truth T] [--checkpoints C] [--config JSON]
//     processes FILE through the window's worker, writes what the window
//     exports (app/export/walk_export.hpp exportWalkTo) and quits, no display.
#include "app/export/walk_export.hpp"
#include "app/map_stage.hpp"
#include "app/plan_walls.hpp"
#include "app/settings.hpp"
#include "app/worker.hpp"
#include "nav/config_json.hpp"
#include "ui/i18n.hpp"
#include "ui/main_window.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QFutureWatcher>
#include <QGuiApplication>
#include <QTimer>
#include <QtConcurrent>

#include <cstdio>
#include <cstdlib>

namespace {

struct Options {
  QCommandLineOption demo{QStringLiteral("demo"),
                          QCoreApplication::translate("main", "Open on the built-in demo.")};
  QCommandLineOption connect{QStringLiteral("connect"),
                             QCoreApplication::translate("main", "Connect to a serial port."),
                             QStringLiteral("PORT")};
  QCommandLineOption baud{QStringLiteral("baud"),
                          QCoreApplication::translate("main", "Baud rate for --connect."),
                          QStringLiteral("N"), QStringLiteral("921600")};
  QCommandLineOption plan{
      QStringLiteral("plan"),
      QCoreApplication::translate("main",
                                  "Open this floor plan first (its calibration beside it); "
                                  "the map estimator runs on it."),
      QStringLiteral("PLAN")};
  QCommandLineOption shot{QStringLiteral("screenshot"),
                          QCoreApplication::translate("main", "Save a screenshot of the window."),
                          QStringLiteral("FILE.png")};
  QCommandLineOption shotAfter{
      QStringLiteral("screenshot-after"),
      QCoreApplication::translate("main", "Seconds before the screenshot (default 5)."),
      QStringLiteral("SECONDS"), QStringLiteral("5")};
  QCommandLineOption quitAfter{QStringLiteral("quit-after"),
                               QCoreApplication::translate("main", "Quit after this many seconds."),
                               QStringLiteral("SECONDS")};
  QCommandLineOption exportDir{
      QStringLiteral("export"),
      QCoreApplication::translate(
          "main",
          "Process FILE as the window does, write its exports (track CSVs, zupt.csv, "
          "metrics.json, report.pdf) to DIR and quit; no display needed."),
      QStringLiteral("DIR")};
  QCommandLineOption truth{QStringLiteral("truth"),
                           QCoreApplication::translate("main", "With --export: the truth file."),
                           QStringLiteral("TRUTH")};
  QCommandLineOption checkpoints{
      QStringLiteral("checkpoints"),
      QCoreApplication::translate("main", "With --export: the checkpoint file."),
      QStringLiteral("CSV")};
  QCommandLineOption config{
      QStringLiteral("config"),
      QCoreApplication::translate("main",
                                  "With --export: parameters (JSON) instead of the saved ones."),
      QStringLiteral("JSON")};

  void addTo(QCommandLineParser& parser) const {
    parser.setApplicationDescription(QCoreApplication::translate(
        "main", "Ground station for foot-mounted inertial navigation."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        QStringLiteral("file"),
        QCoreApplication::translate("main", "Walk log or raw capture to open."),
        QStringLiteral("[FILE]"));
    parser.addOptions({demo, connect, baud, plan, shot, shotAfter, quitAfter, exportDir, truth,
                       checkpoints, config});
  }
};

void setApplicationNames() {
  QCoreApplication::setApplicationName(QStringLiteral("footnav"));
  QCoreApplication::setOrganizationName(QStringLiteral("footnav"));
  QCoreApplication::setApplicationVersion(QStringLiteral(FOOTNAV_VERSION));
}

/// --help, --version and a bad command line need no window: they are answered
/// by a QCoreApplication before QApplication would look for a display (which
/// aborts without one). Returns only when the window is to start.
void answerWithoutDisplay(int argc, char** argv) {
  QStringList args;
  for (int i = 0; i < argc; ++i) args << QString::fromLocal8Bit(argv[i]);
  QCommandLineParser probe;
  const Options untranslated;
  untranslated.addTo(probe);
  const bool windowed = probe.parse(args) && !probe.isSet(QStringLiteral("help")) &&
                        !probe.isSet(QStringLiteral("help-all")) &&
                        !probe.isSet(QStringLiteral("version"));
  if (windowed) return;
  QCoreApplication core(argc, argv);
  setApplicationNames();
  footnav::ui::installTranslations(core, footnav::ui::savedLanguage());
  QCommandLineParser parser;
  const Options options;
  options.addTo(parser);
  parser.process(core);  // prints the help, the version or the error, and exits
  std::exit(0);          // not reached: process() exits for each of the three
}

/// `footnav FILE --export DIR`: the window's worker (WorkerHost) opens and
/// processes FILE, then exportWalkTo writes what the window exports; no
/// widget, no display (offscreen). Exit codes as footnav-cli: 0, 2, 3.
int exportAndQuit(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  setApplicationNames();
  QCommandLineParser parser;
  const Options opts;
  opts.addTo(parser);
  parser.process(app);
  const QStringList files = parser.positionalArguments();
  if (files.size() != 1) {
    std::fprintf(stderr, "footnav: --export takes exactly one FILE\n");
    return 2;
  }
  footnav::PipelineConfig cfg;
  if (parser.isSet(opts.config)) {
    try {
      cfg = footnav::loadConfigFile(parser.value(opts.config).toStdString());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "footnav: %s\n", e.what());
      return 3;
    }
  } else {
    QString error;
    cfg = footnav::app::AppSettings().pipelineConfig(&error);
    if (!error.isEmpty())
      std::fprintf(stderr, "footnav: saved parameters unreadable (%s); defaults used\n",
                   qPrintable(error));
  }
  footnav::app::WorkerHost host;
  host.setConfig(cfg);
  // --plan: the map estimator runs too (as `footnav-cli process --plan`,
  // starting at the truth's first row), and its track is exported, with
  // GeoJSON where the plan has an anchor on the globe.
  footnav::app::MapSetup map;
  std::optional<footnav::app::GeoAnchor> anchor;
  if (parser.isSet(opts.plan)) {
    const QString planPath = parser.value(opts.plan);
    QString why;
    map.walls = footnav::app::loadPlanWalls(planPath, footnav::app::kDefaultWallThreshold, &why);
    if (!map.walls) {
      std::fprintf(stderr, "footnav: %s\n", qPrintable(why));
      return 3;
    }
    map.planName = planPath.toStdString();
    why.clear();
    anchor = footnav::app::readPlanAnchor(planPath, &why);
    if (!why.isEmpty()) std::fprintf(stderr, "footnav: %s\n", qPrintable(why));
    host.setMapSetup(map);
  }
  const QString dir = parser.value(opts.exportDir);
  std::shared_ptr<footnav::app::Walk> walk;
  int rc = 0;
  QObject::connect(host.worker(), &footnav::app::Worker::walkStarted, &app,
                   [&walk](std::shared_ptr<footnav::app::Walk> w) { walk = std::move(w); });
  QObject::connect(host.worker(), &footnav::app::Worker::notice, &app,
                   [](const footnav::app::Notice& n) {
                     std::fprintf(stderr, "footnav: %s\n", qPrintable(n.text));
                   });
  QObject::connect(
      host.worker(), &footnav::app::Worker::loadFinished, &app,
      [&](bool ok, const QString& message) {
        if (!ok || !walk) {
          rc = 3;  // the notice said why
          QCoreApplication::quit();
          return;
        }
        std::fprintf(stderr, "footnav: %s\n", qPrintable(message));
        if (map.enabled() && !footnav::app::mapStartFromTruth(walk->truth)) {
          std::fprintf(stderr,
                       "footnav: --plan: the map estimator starts at the truth's first row, and "
                       "this walk has no truth with a yaw column (--truth): no map track\n");
        }
        auto* watcher = new QFutureWatcher<footnav::app::WalkExportResult>(&app);
        QObject::connect(watcher, &QFutureWatcher<footnav::app::WalkExportResult>::finished, &app,
                         [&rc, watcher] {
                           const footnav::app::WalkExportResult r = watcher->result();
                           std::fprintf(r.ok ? stdout : stderr, "%s\n", qPrintable(r.message));
                           rc = r.ok ? 0 : 3;
                           QCoreApplication::quit();
                         });
        watcher->setFuture(QtConcurrent::run([w = walk, dir, anchor, &map] {
          return footnav::app::exportWalkTo(*w, dir, anchor, {}, &map);
        }));
      });
  footnav::app::LoadRequest req;
  req.path = files.first();
  req.truthPath = parser.value(opts.truth);
  req.checkpointsPath = parser.value(opts.checkpoints);
  req.findReferences = false;  // as `footnav-cli process`: only what is named
  host.openFile(req);
  QGuiApplication::exec();
  return rc;
}

bool wantsExport(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QByteArray a(argv[i]);
    if (a == "--export" || a.startsWith("--export=")) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  answerWithoutDisplay(argc, argv);
  if (wantsExport(argc, argv)) return exportAndQuit(argc, argv);
  // Software rendering everywhere (style.md: OpenGL is the first source of rendering bugs).
  QCoreApplication::setAttribute(Qt::AA_UseSoftwareOpenGL);
  QApplication app(argc, argv);
  setApplicationNames();
  QApplication::setDesktopFileName(QStringLiteral("io.github.footnav.Footnav"));

  // Before any widget exists, so every tr() of the window sees the language (issue 6).
  footnav::ui::installTranslations(app, footnav::ui::savedLanguage());

  QCommandLineParser parser;
  const Options opts;
  opts.addTo(parser);
  parser.process(app);
  const QCommandLineOption& connectOpt = opts.connect;
  const QCommandLineOption& baud = opts.baud;
  const QCommandLineOption& shot = opts.shot;
  const QCommandLineOption& shotAfter = opts.shotAfter;
  const QCommandLineOption& quitAfter = opts.quitAfter;

  footnav::ui::MainWindow window;
  const bool scripted = parser.isSet(shot) || parser.isSet(quitAfter);
  if (!scripted) window.restoreLayout();     // documentation screenshots use the default layout
  window.setAskBeforeDiscarding(!scripted);  // unsaved checkpoints: asked at quit
  window.show();

  if (parser.isSet(opts.plan)) window.openPlan(parser.value(opts.plan));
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
