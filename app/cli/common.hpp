// Small helpers every footnav-cli subcommand shares.
#pragma once

#include "app/cli/command.hpp"

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>

namespace footnav::cli {

/// Parses `args` (subcommand first). Returns an exit code when the command
/// must stop here: 0 after --help (printed to stdout), 2 on a usage error
/// (printed to stderr with a pointer to --help).
[[nodiscard]] inline std::optional<int> parseArgs(QCommandLineParser& parser,
                                                  const QStringList& args,
                                                  const QString& description) {
  parser.setApplicationDescription(description);
  parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
  const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                QStringLiteral("Show this help."));
  parser.addOption(help);
  if (!parser.parse(args)) {
    std::fprintf(stderr, "footnav-cli %s: %s\nTry 'footnav-cli %s --help'.\n",
                 qPrintable(args.value(0)), qPrintable(parser.errorText()),
                 qPrintable(args.value(0)));
    return kExitUsage;
  }
  if (parser.isSet(help)) {
    std::fputs(qPrintable(parser.helpText().replace(
                   QStringLiteral("footnav-cli"), QStringLiteral("footnav-cli ") + args.value(0))),
               stdout);
    return kExitOk;
  }
  return std::nullopt;
}

[[nodiscard]] inline int usageError(const QString& command, const QString& message) {
  std::fprintf(stderr, "footnav-cli %s: %s\nTry 'footnav-cli %s --help'.\n", qPrintable(command),
               qPrintable(message), qPrintable(command));
  return kExitUsage;
}

/// --filters ins,kf,oekf: sets `filters` (in EstimatorId order); returns an
/// error sentence, empty when the list is good.
[[nodiscard]] inline QString parseFilterList(const QString& list, std::array<bool, 3>& filters) {
  filters = {false, false, false};
  for (const QString& f : list.split(',', Qt::SkipEmptyParts)) {
    const QString n = f.trimmed().toLower();
    if (n == "ins") {
      filters[0] = true;
    } else if (n == "kf") {
      filters[1] = true;
    } else if (n == "oekf") {
      filters[2] = true;
    } else {
      return QStringLiteral("unknown filter '%1' (use ins, kf, oekf)").arg(n);
    }
  }
  return {};
}

/// --heading DEG: a finite number of degrees; returns an error sentence, empty when good.
[[nodiscard]] inline QString parseHeading(const QString& value, std::optional<double>& heading) {
  bool ok = false;
  const double h = value.toDouble(&ok);
  if (!ok || !std::isfinite(h)) return QStringLiteral("--heading takes a number of degrees");
  heading = h;
  return {};
}

[[nodiscard]] inline int inputError(const QString& command, const std::string& message) {
  std::fprintf(stderr, "footnav-cli %s: %s\n", qPrintable(command), message.c_str());
  return kExitBadInput;
}

}  // namespace footnav::cli
