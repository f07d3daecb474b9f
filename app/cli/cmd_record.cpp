// footnav-cli record: every sample received to a walk log, every byte to a raw
// capture (cli.md "record and live"; docs/link.md for the files).
#include "app/cli/common.hpp"
#include "app/link/capture_run.hpp"

#include <cstdio>

namespace footnav::cli {

namespace {

int run(const QStringList& args) {
  QCommandLineParser p;
  const link::CaptureCliOptions linkOpts;
  const QCommandLineOption out("out", "Walk log to write (footnav CSV v1).", "LOG");
  linkOpts.addTo(p);
  p.addOption(out);
  if (auto rc = parseArgs(
          p, args,
          "Record a foot module's samples to a walk log (and its bytes to a raw capture).")) {
    return *rc;
  }
  const QString cmd = QStringLiteral("record");
  link::CaptureOptions o;
  o.command = cmd;
  if (const QString e = linkOpts.read(p, o); !e.isEmpty()) return usageError(cmd, e);
  if (!p.isSet(out)) return usageError(cmd, "--out is required");
  o.logPath = p.value(out);

  const link::CaptureResult r = link::runCapture(o, {});
  link::printCaptureSummary(cmd, r);
  const std::uint64_t dropped = r.recorder.logBytesDropped + r.recorder.rawBytesDropped;
  if (r.end != link::CaptureEnd::OpenFailed) {
    std::fprintf(stderr, "recorded: %llu samples to %s",
                 static_cast<unsigned long long>(r.recorder.samples), qPrintable(o.logPath));
    if (!o.rawPath.isEmpty()) {
      std::fprintf(stderr, "; %llu bytes in %llu records to %s",
                   static_cast<unsigned long long>(r.recorder.rawBytes),
                   static_cast<unsigned long long>(r.recorder.rawChunks), qPrintable(o.rawPath));
    }
    std::fprintf(stderr, "\n");
  }
  if (r.recordingFailed || dropped > 0) {
    std::fprintf(stderr,
                 "footnav-cli record: the recording is incomplete: %llu bytes could not be written "
                 "(see the message above).\n",
                 static_cast<unsigned long long>(dropped));
    if (!link::captureFailedOnDevice(r)) return kExitBadInput;  // cli.md: the file is the problem
  }
  return link::captureFailedOnDevice(r) ? kExitDevice : kExitOk;
}

const Registrar kRegistrar("record", "Record a foot module (serial port or pty) to a walk log.",
                           run);

}  // namespace
}  // namespace footnav::cli
