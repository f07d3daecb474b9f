// footnav-cli subcommands register themselves here; main.cpp dispatches.
// Exit status (cli.md): 0 done, 2 bad usage, 3 bad input, 4 device error.
#pragma once

#include <QStringList>

#include <functional>
#include <map>
#include <string>

namespace footnav::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitBadInput = 3;
inline constexpr int kExitDevice = 4;

/// `args` holds the subcommand name first, then its options (as QCommandLineParser wants).
using CommandFn = std::function<int(const QStringList& args)>;

struct Command {
  std::string summary;
  CommandFn run;
};

std::map<std::string, Command>& commands();

struct Registrar {
  Registrar(const std::string& name, const std::string& summary, CommandFn fn) {
    commands()[name] = Command{summary, std::move(fn)};
  }
};

}  // namespace footnav::cli
