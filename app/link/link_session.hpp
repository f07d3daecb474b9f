// One live connection end to end: a ByteSource's bytes go to the recorder's
// raw capture first (before anything can fail), then through the decoder
// (nav/io StreamDecoder) into samples, which go to the walk log and to the
// caller's sink. Lives in the worker thread with its source; used alike by
// `footnav-cli record`/`live` and the window's worker.
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/link_options.hpp"
#include "app/link/recorder.hpp"
#include "app/link/ximu3_host.hpp"
#include "nav/io/openshoe.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QObject>

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace footnav::link {

class LinkSession : public QObject {
  Q_OBJECT
 public:
  using SampleSink = std::function<void(std::span<const ImuSample>)>;

  /// `source` and `recorder` (optional) are not owned and must outlive the session.
  LinkSession(ByteSource* source, io::Encoding encoding, Recorder* recorder = nullptr,
              QObject* parent = nullptr);

  void setSampleSink(SampleSink sink) { m_sink = std::move(sink); }
  /// Starts or stops writing to `recorder` (not owned; nullptr: none) mid-session,
  /// as the window's Record button does.
  void setRecorder(Recorder* recorder);
  /// The protocol choice of `options` (before the first byte): setProtocol, then
  /// OpenShoe's decoder (useOpenShoe) or the x-IMU3 settings (useXImu3, talking
  /// to the device when `talk`; a replayed capture cannot be talked to).
  void configure(const LinkOptions& options, bool talk);
  /// Switches to the OpenShoe decoder (before the first byte). In lossless mode
  /// every good package is acknowledged to the module through the source.
  void useOpenShoe(const io::openshoe::DecoderOptions& opts);
  /// x-IMU3 settings (before the first byte): the accelerometer range for the
  /// decoder and, with `talk`, the host's start-up commands (ximu3_host.hpp),
  /// sent once the stream is recognised as x-IMU3 (or at connect when forced).
  void useXImu3(const XImu3Settings& settings, bool talk);
  /// Fnb1 (automatic), XImu3 (forced) or OpenShoe (then call useOpenShoe).
  void setProtocol(LinkProtocol p);
  /// The x-IMU3 start-up conversation, when useXImu3(..., true) was called.
  [[nodiscard]] const XImu3Host* xImu3Host() const { return m_xHost.get(); }
  [[nodiscard]] LinkProtocol protocol() const { return m_protocol; }
  [[nodiscard]] const io::openshoe::Decoder& openShoeDecoder() const { return m_openShoe; }
  /// Step-wise dead-reckoning packages (OpenShoe 0x34 output) received so far.
  [[nodiscard]] const std::vector<io::openshoe::StepDisplacement>& steps() const { return m_steps; }
  /// End of stream: lets the decoder finish a last text line.
  void finish();
  /// Before the source closes: a module told to start on connect
  /// (SerialSettings::startRateHz) is told to stop, and the command given up
  /// to 200 ms to leave.
  void stopStream();

  [[nodiscard]] const io::StreamDecoder& decoder() const { return m_decoder; }
  [[nodiscard]] ByteSource* source() const { return m_source; }
  [[nodiscard]] std::uint64_t samples() const { return m_samples; }
  [[nodiscard]] std::uint64_t bytes() const { return m_bytes; }
  [[nodiscard]] int disconnects() const { return m_disconnects; }
  /// Host arrival (monotonicUs) of the bytes the samples being delivered came in.
  [[nodiscard]] qint64 arrivalUs() const { return m_arrivalUs; }
  /// The rate the module announced (FNB1 info frame, x-IMU3 answers); 0 if none (OpenShoe).
  [[nodiscard]] double announcedRateHz() const;
  /// The receiver's counters in FNB1 terms (OpenShoe's packages as frames,
  /// checksum errors as CRC errors, package-number gaps as lost samples).
  [[nodiscard]] io::DecoderCounters counters() const;
  /// "frames_ok=... crc_errors=... lost_samples=..." (the receiver's counters, one line;
  /// OpenShoe: packages=... checksum_errors=... lost_samples=... acks_sent=...).
  [[nodiscard]] QString countersLine() const;

 signals:
  /// The decoder learned the device info (0x10 frame, `#` lines, x-IMU3 answers).
  void deviceInfoChanged();
  /// A sentence for the user (an x-IMU3 command refused or unanswered).
  void problem(const QString& sentence);

 private:
  void onBytes(const QByteArray& data, qint64 hostTimeUs);
  void onConnection(bool connected, const QString& message);
  void deliver();

  ByteSource* m_source;
  Recorder* m_recorder;
  io::Encoding m_encoding;
  io::StreamDecoder m_decoder;
  std::unique_ptr<XImu3Host> m_xHost;
  bool m_holdForAnswers = true;   ///< cleared by finish()
  std::vector<ImuSample> m_held;  ///< samples waiting for the x-IMU3's answers (recording)
  qint64 m_arrivalUs = 0;         ///< host arrival of the bytes being decoded
  qint64 m_heldArrivalUs = 0;     ///< of the newest held sample
  LinkProtocol m_protocol = LinkProtocol::Fnb1;
  io::openshoe::Decoder m_openShoe;
  std::vector<io::openshoe::StepDisplacement> m_steps;
  SampleSink m_sink;
  std::vector<ImuSample> m_batch;
  std::size_t m_infoSize = 0;
  std::uint64_t m_samples = 0;
  std::uint64_t m_bytes = 0;
  int m_disconnects = 0;
  std::uint64_t m_acksSent = 0;
};

}  // namespace footnav::link
