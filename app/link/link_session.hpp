// One live connection end to end: a ByteSource's bytes go to the recorder's
// raw capture first (before anything can fail), then through the decoder
// (nav/io StreamDecoder) into samples, which go to the walk log and to the
// caller's sink. Lives in the worker thread with its source; used alike by
// `footnav-cli record`/`live` and the window's worker.
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/recorder.hpp"
#include "nav/io/openshoe.hpp"
#include "nav/io/stream_decoder.hpp"

#include <QObject>

#include <functional>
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
  /// Switches to the OpenShoe decoder (before the first byte). In lossless mode
  /// every good package is acknowledged to the module through the source.
  void useOpenShoe(const io::openshoe::DecoderOptions& opts);
  [[nodiscard]] LinkProtocol protocol() const { return m_protocol; }
  [[nodiscard]] const io::openshoe::Decoder& openShoeDecoder() const { return m_openShoe; }
  /// Step-wise dead-reckoning packages (OpenShoe 0x34 output) received so far.
  [[nodiscard]] const std::vector<io::openshoe::StepDisplacement>& steps() const { return m_steps; }
  /// End of stream: lets the decoder finish a last text line.
  void finish();

  [[nodiscard]] const io::StreamDecoder& decoder() const { return m_decoder; }
  [[nodiscard]] ByteSource* source() const { return m_source; }
  [[nodiscard]] std::uint64_t samples() const { return m_samples; }
  [[nodiscard]] std::uint64_t bytes() const { return m_bytes; }
  [[nodiscard]] int disconnects() const { return m_disconnects; }
  /// "frames_ok=... crc_errors=... lost_samples=..." (the receiver's counters, one line;
  /// OpenShoe: packages=... checksum_errors=... lost_samples=... acks_sent=...).
  [[nodiscard]] QString countersLine() const;

 signals:
  /// The decoder learned the device info (0x10 frame or `#` lines).
  void deviceInfoChanged();

 private:
  void onBytes(const QByteArray& data, qint64 hostTimeUs);
  void onConnection(bool connected, const QString& message);
  void deliver();

  ByteSource* m_source;
  Recorder* m_recorder;
  io::StreamDecoder m_decoder;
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
