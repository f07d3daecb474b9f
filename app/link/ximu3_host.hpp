// The host side of an x-IMU3 connection (x-imu3-protocol.md section 5): once
// the link's decoder has recognised the stream, ask who the device is (ping,
// serial number, firmware and hardware versions) and set the data messages
// and rates the user chose (inertial and magnetometer rate divisors, AHRS and
// high-g outputs off, binary or ASCII form), then `apply`. One command at a
// time; each is resent after 500 ms without its answer, twice, as the x-io API
// does, then given up (and said). There is no start command: the device
// streams whenever its interface's data messages are enabled, so the samples
// flow throughout. Used alike by LinkSession (footnav-cli) and the window's worker.
#pragma once

#include "app/link/byte_source.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QElapsedTimer>
#include <QObject>
#include <QStringList>
#include <QTimer>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace footnav::link {

/// What to set on connect (docs/link.md "x-IMU3").
struct XImu3Settings {
  int inertialHz = 400;       ///< 400 / divisor: 400, 200, 100, 80, 50, ... (0 = leave as it is)
  int magnetometerHz = 20;    ///< 20 / divisor: 20, 10, 5, 4, 2, 1 (0 = leave as it is)
  bool binary = true;         ///< binary data messages (else ASCII)
  bool configure = true;      ///< false: identify only, change nothing
  double accelRangeG = 24.0;  ///< 24 (current units) or 16 (units made before 2020)
  static constexpr std::array<double, 2> kAccelRangesG = {24.0, 16.0};  ///< what validate() takes

  /// The inertial rates validate() takes, highest first (400 Hz / the
  /// documented divisors), and the magnetometer's (20 Hz / its divisors); 0
  /// (leave as it is) is taken too.
  [[nodiscard]] static std::vector<int> inertialRates();
  [[nodiscard]] static std::vector<int> magnetometerRates();

  /// Checks the rates against the documented divisors; empty when good, else a sentence.
  [[nodiscard]] QString validate() const;
  /// The decoder options these settings imply (accelerometer range).
  [[nodiscard]] io::ximu3::DecoderOptions decoderOptions() const;
};

/// One host-to-device command: `{"key":value}` + LF.
struct XImu3Command {
  std::string key;
  std::string value = "null";  ///< JSON text
  [[nodiscard]] QByteArray bytes() const;
};

/// "x-IMU3 0F00DF00, firmware v1.0.0, 400 Hz, binary" from the decoder's device
/// info (empty unless it is an x-IMU3's).
[[nodiscard]] QString xImu3Summary(const Metadata& info, double rateHz);

/// The commands of the start-up, in order (pure: for tests and the virtual module).
[[nodiscard]] std::vector<XImu3Command> xImu3StartupCommands(const XImu3Settings& s);

class XImu3Host : public QObject {
  Q_OBJECT
 public:
  /// `source` is not owned and must outlive this object.
  XImu3Host(ByteSource* source, const XImu3Settings& settings, QObject* parent = nullptr);

  /// Call after every feed of the decoder: starts the conversation once the
  /// stream is x-IMU3, and takes the answers.
  void afterFeed(io::StreamDecoder& decoder);
  /// A new connection (reconnect): the conversation starts again.
  void reset();

  [[nodiscard]] bool started() const { return m_started; }
  [[nodiscard]] bool done() const { return m_started && m_next >= m_commands.size(); }
  /// Commands that failed or got no answer, as sentences.
  [[nodiscard]] const QStringList& problems() const { return m_problems; }
  [[nodiscard]] int answered() const { return m_answered; }
  [[nodiscard]] int sent() const { return m_sent; }

 signals:
  /// The start-up conversation ended (every command answered or given up).
  void finished();
  /// A command failed or went unanswered (a sentence for the user).
  void problem(const QString& sentence);

 private:
  void sendCurrent();
  void advance();
  void onTimeout();

  ByteSource* m_source;
  std::vector<XImu3Command> m_commands;
  std::size_t m_next = 0;
  int m_tries = 0;
  bool m_started = false;
  int m_answered = 0;
  int m_sent = 0;
  QStringList m_problems;
  QTimer m_timer;
};

}  // namespace footnav::link
