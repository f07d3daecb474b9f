// footnav-cli: the ground station's work without a window (spec: cli.md).
#include "app/cli/command.hpp"

#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>
#include <cstring>
#include <memory>

namespace footnav::cli {
std::map<std::string, Command>& commands() {
  static std::map<std::string, Command> registry;
  return registry;
}
}  // namespace footnav::cli

namespace {
void printUsage(std::FILE* to) {
  std::fprintf(to, "Usage: footnav-cli COMMAND [OPTIONS]\n\nCommands:\n");
  for (const auto& [name, cmd] : footnav::cli::commands()) {
    std::fprintf(to, "  %-16s %s\n", name.c_str(), cmd.summary.c_str());
  }
  std::fprintf(to,
               "\nEvery command has --help. Exit status: 0 done, 2 bad usage, 3 bad input, "
               "4 device error.\n");
}
}  // namespace

int main(int argc, char** argv) {
  // `figures`, `export` and `analyze --plot` draw with QPainter alone and
  // need a QGuiApplication (fonts, offscreen); everything else runs on a
  // QCoreApplication so footnav-cli works on a headless box without a display.
  // footnav-cli links no Widgets (issue 13).
  bool gui = false;
  const bool figures =
      argc > 1 && (std::strcmp(argv[1], "figures") == 0 || std::strcmp(argv[1], "export") == 0);
  if (argc > 1 && std::strcmp(argv[1], "analyze") == 0) {
    for (int i = 2; i < argc; ++i) {
      gui = gui || std::strcmp(argv[i], "--plot") == 0 || std::strncmp(argv[i], "--plot=", 7) == 0;
    }
  }
  if ((gui || figures) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  std::unique_ptr<QCoreApplication> app;
  if (gui || figures) {
    app = std::make_unique<QGuiApplication>(argc, argv);
  } else {
    app = std::make_unique<QCoreApplication>(argc, argv);
  }
  QCoreApplication::setApplicationName(QStringLiteral("footnav-cli"));
  QCoreApplication::setOrganizationName(QStringLiteral("footnav"));
  QCoreApplication::setApplicationVersion(QStringLiteral(FOOTNAV_VERSION));
  QStringList args = QCoreApplication::arguments();
  if (args.size() < 2) {
    printUsage(stderr);
    return footnav::cli::kExitUsage;
  }
  const QString name = args.at(1);
  if (name == QLatin1String("--help") || name == QLatin1String("-h") ||
      name == QLatin1String("help")) {
    printUsage(stdout);
    return footnav::cli::kExitOk;
  }
  if (name == QLatin1String("--version")) {
    std::printf("footnav-cli %s\n", FOOTNAV_VERSION);
    return footnav::cli::kExitOk;
  }
  auto& registry = footnav::cli::commands();
  const auto it = registry.find(name.toStdString());
  if (it == registry.end()) {
    std::fprintf(stderr, "footnav-cli: unknown command '%s'\n\n", qPrintable(name));
    printUsage(stderr);
    return footnav::cli::kExitUsage;
  }
  args.removeFirst();  // program name; the subcommand stays first for its parser
  return it->second.run(args);
}
