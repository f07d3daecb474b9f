// Where a live byte stream comes from: a serial port (or pseudo-terminal), or
// the built-in virtual foot module. Lives in the worker thread; every call to
// it is made from that thread (queued from elsewhere).
#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>

#include <chrono>

namespace footnav::link {

/// The host's monotonic clock in microseconds (CLOCK_MONOTONIC on Linux, so the
/// same across processes): the arrival stamp of bytesArrived and of raw captures.
[[nodiscard]] inline qint64 monotonicUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// Which wire protocol the module speaks: Fnb1 is the automatic choice (by the
/// stream) between FNB1 binary, FNB1 text (serial-protocol.md) and the x-IMU3
/// (x-imu3-protocol.md); XImu3 forces the x-IMU3; OpenShoe is the OpenShoe /
/// oblu family (nav/io/openshoe.hpp), which streams only when asked to.
enum class LinkProtocol { Fnb1, OpenShoe, XImu3 };
/// "auto" or "fnb1" | "x-imu3" (or "ximu3") | "openshoe" (or "oblu"); throws
/// std::invalid_argument otherwise.
[[nodiscard]] LinkProtocol linkProtocolFromString(const QString& s);

class ByteSource : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;
  ~ByteSource() override = default;

  /// Starts delivering bytes. Returns false (and emits errorOccurred) when it cannot.
  virtual bool open() = 0;
  /// Stops; emits connectionChanged(false, ...) if it was connected. Idempotent.
  virtual void close() = 0;
  [[nodiscard]] virtual bool isOpen() const = 0;
  /// Human-readable name ("/dev/ttyACM0 (FM9, 1234:5678)", "virtual module").
  [[nodiscard]] virtual QString description() const = 0;
  /// Sends host-to-module bytes (commands); no-op where unsupported.
  virtual void write(const QByteArray& bytes) { Q_UNUSED(bytes); }

 signals:
  /// Bytes as received, stamped with the host's monotonic clock (us) at arrival.
  void bytesArrived(const QByteArray& data, qint64 hostTimeUs);
  /// Connected / disconnected (unplugged cable, hang-up), with a sentence for the user.
  void connectionChanged(bool connected, const QString& message);
  /// An error worth showing once (missing port, busy port, permission denied).
  void errorOccurred(const QString& message);
  /// No more bytes will come (a replay or a finite virtual walk ended). A serial
  /// port never emits it: for a port, the end is a hang-up (connectionChanged).
  void finished();
};

}  // namespace footnav::link
