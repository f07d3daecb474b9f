#include "app/link/capture_run.hpp"

#include "app/link/quit_on_signal.hpp"
#include "app/link/raw_capture.hpp"
#include "app/link/raw_replay_source.hpp"
#include "app/link/recorder.hpp"
#include "app/link/serial_source.hpp"

#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace footnav::link {
namespace {

bool isRawCaptureFile(const QString& path) {
  if (!QFileInfo(path).isFile()) return false;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return false;
  return f.read(sizeof kRawMagic) == QByteArray(kRawMagic, sizeof kRawMagic);
}

void say(const CaptureOptions& o, const QString& text) {
  std::fprintf(stderr, "footnav-cli %s: %s\n", qPrintable(o.command), qPrintable(text));
}

std::unique_ptr<ByteSource> makeSource(const CaptureOptions& o) {
  if (isRawCaptureFile(o.port)) return std::make_unique<RawReplaySource>(o.port, o.replaySpeed);
  SerialSettings s = serialSettings(o.port, o.baud, o);
  s.reconnect = o.reconnectTimeoutS > 0;
  return std::make_unique<SerialSource>(s);
}

}  // namespace

CaptureResult runCapture(const CaptureOptions& opts, CaptureSink sink) {
  CaptureResult result;
  QEventLoop loop;
  QuitOnSignal quitter;
  std::unique_ptr<ByteSource> source = makeSource(opts);
  Recorder recorder;
  LinkSession session(source.get(), opts.encoding, &recorder);
  // A capture being replayed cannot be talked to.
  session.configure(opts, qobject_cast<RawReplaySource*>(source.get()) == nullptr);
  QObject::connect(&session, &LinkSession::problem, [&](const QString& s) {
    result.xImu3Problems << s;
    say(opts, s);
  });
  QObject::connect(&session, &LinkSession::deviceInfoChanged, [&] {
    const Metadata& info = session.decoder().deviceInfo();
    if (session.decoder().xImu3() == nullptr || metaValue(info, "serial_number").empty()) return;
    if (session.xImu3Host() != nullptr && !session.xImu3Host()->done()) return;
    say(opts,
        QStringLiteral("the x-IMU3 answered: name %1, serial number %2, firmware %3, hardware %4.")
            .arg(QString::fromStdString(metaValue(info, "device_name", "?")),
                 QString::fromStdString(metaValue(info, "serial_number", "?")),
                 QString::fromStdString(metaValue(info, "firmware_version", "?")),
                 QString::fromStdString(metaValue(info, "hardware_version", "?"))));
  });
  if (sink) {
    session.setSampleSink([&session, sink = std::move(sink)](std::span<const ImuSample> b) {
      sink(b, session.decoder());
    });
  }
  const qint64 startUs = monotonicUs();

  const auto end = [&](CaptureEnd why) {
    result.end = why;
    loop.quit();
  };
  QObject::connect(&recorder, &Recorder::errorOccurred, [&](const QString& s) {
    result.recordingFailed = true;
    say(opts, s);
  });
  QObject::connect(source.get(), &ByteSource::errorOccurred,
                   [&](const QString& s) { say(opts, s); });
  QTimer hangupDeadline;
  hangupDeadline.setSingleShot(true);
  hangupDeadline.setTimerType(Qt::PreciseTimer);
  QObject::connect(&hangupDeadline, &QTimer::timeout, [&] {
    say(opts, QStringLiteral("the port did not come back within %1 s; giving up.")
                  .arg(opts.reconnectTimeoutS));
    end(CaptureEnd::HangupTimeout);
  });
  QObject::connect(source.get(), &ByteSource::connectionChanged,
                   [&](bool connected, const QString& message) {
                     say(opts, message);
                     if (connected) {
                       hangupDeadline.stop();
                     } else if (opts.reconnectTimeoutS > 0) {
                       hangupDeadline.start(static_cast<int>(opts.reconnectTimeoutS * 1000));
                     } else {
                       end(CaptureEnd::HangupTimeout);
                     }
                   });
  QObject::connect(source.get(), &ByteSource::finished, [&] { end(CaptureEnd::EndOfStream); });
  QObject::connect(&quitter, &QuitOnSignal::signalled, [&](int) { end(CaptureEnd::Signal); });
  QTimer duration;
  duration.setSingleShot(true);
  duration.setTimerType(Qt::PreciseTimer);  // a coarse timer may fire 5 % early
  QObject::connect(&duration, &QTimer::timeout, [&] { end(CaptureEnd::Duration); });

  RecorderConfig rc;
  rc.logPath = opts.logPath;
  rc.rawPath = opts.rawPath;
  rc.sourceName = opts.port;
  rc.extraMeta = {{"baud", std::to_string(opts.baud)}};
  if (!source->open()) {
    result.end = CaptureEnd::OpenFailed;
  } else {
    // Files are made only for a port that opened; no byte is read before the loop runs.
    if (!opts.logPath.isEmpty() || !opts.rawPath.isEmpty()) {
      recorder.start(rc);
      recorder.appendEvent(QStringLiteral("connected: ") + source->description(), monotonicUs());
    }
    if (opts.durationS > 0) duration.start(static_cast<int>(opts.durationS * 1000));
    loop.exec();
  }
  session.finish();
  session.stopStream();
  // The run's own close is no hang-up: nothing more to say or count.
  QObject::disconnect(source.get(), nullptr, nullptr, nullptr);
  recorder.appendEvent(QStringLiteral("disconnected: end of the run"), monotonicUs());
  source->close();
  recorder.stop();
  result.countersLine = session.countersLine();
  result.samples = session.samples();
  result.bytes = session.bytes();
  result.seconds = double(monotonicUs() - startUs) * 1e-6;
  result.deviceInfo = session.decoder().deviceInfo();
  result.rateHz = session.decoder().announcedRateHz();
  result.counters = session.counters();
  if (const io::ximu3::Decoder* x = session.decoder().xImu3()) result.xImu3 = x->counters();
  result.recorder = recorder.counters();
  return result;
}

void CaptureCliOptions::addTo(QCommandLineParser& p) const {
  p.addOptions({port, baud, duration, raw, encoding, reconnect, startRate, info, speed, protocol,
                lossless, xRate, xMagRate, xForm, xKeep, accelRange});
}

QString CaptureCliOptions::read(const QCommandLineParser& p, CaptureOptions& o) const {
  if (!p.isSet(port)) return QStringLiteral("--port is required");
  o.port = p.value(port);
  bool ok = false;
  o.baud = p.value(baud).toInt(&ok);
  if (!ok || o.baud <= 0) return QStringLiteral("--baud takes a positive integer");
  if (p.isSet(duration)) {
    o.durationS = p.value(duration).toDouble(&ok);
    if (!ok || !std::isfinite(o.durationS) || o.durationS <= 0)
      return QStringLiteral("--duration takes seconds > 0");
  }
  o.reconnectTimeoutS = p.value(reconnect).toDouble(&ok);
  if (!ok || !std::isfinite(o.reconnectTimeoutS) || o.reconnectTimeoutS < 0) {
    return QStringLiteral("--reconnect-timeout takes seconds >= 0");
  }
  const QString enc = p.value(encoding).toLower();
  if (enc != "auto" && enc != "binary" && enc != "text" && enc != "x-imu3")
    return QStringLiteral("--encoding takes auto, binary, text or x-imu3");
  o.encoding = io::encodingFromString(enc.toStdString());
  if (p.isSet(startRate)) {
    const int r = p.value(startRate).toInt(&ok);
    if (!ok || r < 0 || r > 65535) return QStringLiteral("--start-rate takes 0..65535 Hz");
    o.startRateHz = static_cast<std::uint16_t>(r);
  }
  o.requestInfo = p.isSet(info);
  o.replaySpeed = p.value(speed).toDouble(&ok);
  if (!ok || o.replaySpeed < 0) return QStringLiteral("--replay-speed takes a factor >= 0");
  if (p.isSet(raw)) o.rawPath = p.value(raw);
  try {
    o.protocol = linkProtocolFromString(p.value(protocol));
  } catch (const std::invalid_argument& e) {
    return QString::fromStdString(e.what());
  }
  o.openShoeLossless = p.isSet(lossless);
  o.xImu3.inertialHz = p.value(xRate).toInt(&ok);
  if (!ok) return QStringLiteral("--ximu3-rate takes a rate in Hz");
  o.xImu3.magnetometerHz = p.value(xMagRate).toInt(&ok);
  if (!ok) return QStringLiteral("--ximu3-mag-rate takes a rate in Hz");
  const QString form = p.value(xForm).toLower();
  if (form != "binary" && form != "ascii")
    return QStringLiteral("--ximu3-form takes binary or ascii");
  o.xImu3.binary = form == "binary";
  o.xImu3.configure = !p.isSet(xKeep);
  o.xImu3.accelRangeG = p.value(accelRange).toDouble(&ok);
  if (!ok) return QStringLiteral("--accel-range takes 24 or 16");
  if (const QString e = o.xImu3.validate(); !e.isEmpty()) return e;
  return {};
}

bool captureFailedOnDevice(const CaptureResult& r) {
  switch (r.end) {
    case CaptureEnd::OpenFailed:
    case CaptureEnd::HangupTimeout:
      return true;
    default:
      return false;
  }
}

const char* captureEndText(CaptureEnd e) {
  switch (e) {
    case CaptureEnd::Duration:
      return "the duration was reached";
    case CaptureEnd::Signal:
      return "interrupted";
    case CaptureEnd::EndOfStream:
      return "end of stream";
    case CaptureEnd::OpenFailed:
      return "the port could not be opened";
    case CaptureEnd::HangupTimeout:
      return "the module hung up and did not come back";
  }
  return "";
}

void printCaptureSummary(const QString& cmd, const CaptureResult& r) {
  std::fprintf(stderr, "footnav-cli %s: stopped: %s after %.1f s; %llu bytes, %llu samples.\n",
               qPrintable(cmd), captureEndText(r.end), r.seconds,
               static_cast<unsigned long long>(r.bytes),
               static_cast<unsigned long long>(r.samples));
  std::fprintf(stderr, "counters: %s\n", qPrintable(r.countersLine));
}

}  // namespace footnav::link
