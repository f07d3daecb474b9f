// Runs footnav-cli from a Qt test and keeps what it said (shared by the
// CLI tests so each does not carry its own copy).
#pragma once

#include <QByteArray>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace footnav::testing {

struct CliRun {
  int code = -1;  ///< exit code; -1 when it crashed or did not finish
  QByteArray out;
  QByteArray err;
};

inline CliRun runCli(const QStringList& args, int timeoutMs = 300000) {
  QProcess p;
  p.start(QStringLiteral(FOOTNAV_CLI), args);
  CliRun r;
  if (!p.waitForFinished(timeoutMs)) return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

}  // namespace footnav::testing
