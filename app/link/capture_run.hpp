// One receiving run for `footnav-cli record` and `live` (cli.md): open the
// port (or replay a raw capture), decode, record, and end at --duration, at
// end of stream, on SIGINT/SIGTERM, or when a hang-up outlasts the reconnect
// timeout. Progress and problems go to stderr as sentences.
#pragma once

#include "app/link/link_session.hpp"
#include "app/link/ximu3_host.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>

namespace footnav::link {

/// The port, the run's length and files, and how to read and talk to the module (LinkOptions).
struct CaptureOptions : LinkOptions {
  QString command = QStringLiteral("record");  ///< for messages
  QString port;  ///< serial port, pty, symlink, or an FNRAW1 capture file
  qint32 baud = 921600;
  io::Encoding encoding = io::Encoding::Auto;
  QString logPath;         ///< walk log; empty = none
  QString rawPath;         ///< raw capture; empty = none
  double durationS = 0.0;  ///< 0 = until the stream ends or a signal
  double reconnectTimeoutS = 5.0;
  double replaySpeed = 0.0;  ///< for a capture file: 0 = as fast as possible
};

enum class CaptureEnd { Duration, Signal, EndOfStream, OpenFailed, HangupTimeout };

struct CaptureResult {
  CaptureEnd end = CaptureEnd::Duration;
  QString countersLine;  ///< the receiver's counters (LinkSession::countersLine)
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;
  double seconds = 0.0;  ///< wall time of the run
  Metadata deviceInfo;
  double rateHz = 0.0;  ///< announced by the module, 0 if not
  io::DecoderCounters counters;
  std::optional<io::ximu3::Counters> xImu3;  ///< the stream was x-IMU3: all its counters
  QStringList xImu3Problems;                 ///< commands it refused or left unanswered
  RecorderCounters recorder;
  bool recordingFailed = false;  ///< a file could not be written (the sentence was printed)
};

/// Sees every decoded batch, with the decoder (announced rate, device info, counters).
using CaptureSink = std::function<void(std::span<const ImuSample>, const io::StreamDecoder&)>;

/// Runs an event loop until the end; `sink` (may be empty) sees every decoded batch.
[[nodiscard]] CaptureResult runCapture(const CaptureOptions& opts, CaptureSink sink);

/// The command-line options `record` and `live` share (cli.md).
struct CaptureCliOptions {
  QCommandLineOption port{
      "port", "Serial port, pseudo-terminal or symlink (or an FNRAW1 capture to replay).", "PORT"};
  QCommandLineOption baud{"baud", "Baud rate (921600 for binary, 115200 for text modules).", "N",
                          "921600"};
  QCommandLineOption duration{"duration", "Stop after S seconds.", "S"};
  QCommandLineOption raw{"raw", "Also write every byte as received (FNRAW1 capture).", "FILE"};
  QCommandLineOption encoding{"encoding", "auto, binary or text.", "ENC", "auto"};
  QCommandLineOption reconnect{
      "reconnect-timeout",
      "After a hang-up, wait S seconds for the port to come back, then exit 4.", "S", "5"};
  QCommandLineOption startRate{
      "start-rate", "Send the FNB1 start command at HZ on connect (stop at the end).", "HZ"};
  QCommandLineOption info{"request-info", "Send the FNB1 device-info request on connect."};
  QCommandLineOption speed{
      "replay-speed", "Replaying a capture: speed factor (0 = as fast as possible).", "X", "0"};
  QCommandLineOption protocol{"protocol",
                              "auto (FNB1 binary or text, or x-IMU3, told by the stream), x-imu3, "
                              "or openshoe (OpenShoe / oblu modules; fnb1 = auto).",
                              "P", "auto"};
  QCommandLineOption xRate{"ximu3-rate", "x-IMU3: inertial rate to set on connect, Hz.", "HZ",
                           "400"};
  QCommandLineOption xMagRate{"ximu3-mag-rate", "x-IMU3: magnetometer rate to set, Hz.", "HZ",
                              "20"};
  QCommandLineOption xForm{"ximu3-form", "x-IMU3: data messages to ask for: binary or ascii.",
                           "FORM", "binary"};
  QCommandLineOption xKeep{"ximu3-keep-settings",
                           "x-IMU3: only identify the device; change none of its settings."};
  QCommandLineOption accelRange{
      "accel-range", "x-IMU3 accelerometer range for the clipping count: 24 or 16 (before 2020).",
      "G", "24"};
  QCommandLineOption lossless{"lossless",
                              "OpenShoe: lossless mode (the host acknowledges every package)."};

  void addTo(QCommandLineParser& p) const;
  /// Fills `o`; returns a message for a bad or missing value, empty when all is well.
  [[nodiscard]] QString read(const QCommandLineParser& p, CaptureOptions& o) const;
};

/// cli.md exit status 4: the port could not be opened, or hung up for good.
[[nodiscard]] bool captureFailedOnDevice(const CaptureResult& r);
[[nodiscard]] const char* captureEndText(CaptureEnd e);
/// "stopped: ... after N s; bytes, samples" and the counters line, on stderr.
void printCaptureSummary(const QString& cmd, const CaptureResult& r);

}  // namespace footnav::link
