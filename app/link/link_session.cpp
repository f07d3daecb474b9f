#include "app/link/link_session.hpp"

namespace footnav::link {

LinkSession::LinkSession(ByteSource* source, io::Encoding encoding, Recorder* recorder,
                         QObject* parent)
    : QObject(parent), m_source(source), m_recorder(recorder), m_decoder(encoding) {
  connect(m_source, &ByteSource::bytesArrived, this, &LinkSession::onBytes);
  connect(m_source, &ByteSource::connectionChanged, this, &LinkSession::onConnection);
}

void LinkSession::onBytes(const QByteArray& data, qint64 hostTimeUs) {
  if (m_recorder != nullptr) m_recorder->appendRaw(data, hostTimeUs);
  m_bytes += static_cast<std::uint64_t>(data.size());
  const auto* p = reinterpret_cast<const std::uint8_t*>(data.constData());
  m_decoder.feed(std::span<const std::uint8_t>(p, static_cast<std::size_t>(data.size())), m_batch);
  deliver();
}

void LinkSession::onConnection(bool connected, const QString& message) {
  if (!connected) ++m_disconnects;
  if (m_recorder != nullptr) {
    m_recorder->appendEvent(
        (connected ? QStringLiteral("connected: ") : QStringLiteral("disconnected: ")) + message,
        monotonicUs());
    m_recorder->flush(!connected);  // a hang-up: everything so far goes to the disk now
  }
}

void LinkSession::finish() {
  m_decoder.finish(m_batch);
  deliver();
  if (m_recorder != nullptr) m_recorder->flush(true);
}

void LinkSession::deliver() {
  if (m_decoder.deviceInfo().size() != m_infoSize) {
    m_infoSize = m_decoder.deviceInfo().size();
    emit deviceInfoChanged();
  }
  if (m_batch.empty()) return;
  m_samples += m_batch.size();
  if (m_recorder != nullptr) {
    m_recorder->appendSamples(m_batch, m_decoder.deviceInfo(), m_decoder.announcedRateHz());
  }
  if (m_sink) m_sink(m_batch);
  m_batch.clear();
}

QString LinkSession::countersLine() const {
  const io::DecoderCounters& c = m_decoder.counters();
  return QStringLiteral(
             "encoding=%1 bytes=%2 frames_ok=%3 samples=%4 crc_errors=%5 bytes_skipped=%6 "
             "bytes_outside_good_frames=%7 unknown_frames=%8 rejected_samples=%9 "
             "lost_samples=%10 bad_text_lines=%11 disconnects=%12")
      .arg(QString::fromStdString(io::toString(m_decoder.encoding())))
      .arg(c.bytes)
      .arg(c.framesOk)
      .arg(c.samples)
      .arg(c.crcErrors)
      .arg(c.bytesSkipped)
      .arg(c.bytesOutsideGoodFrames)
      .arg(c.unknownFrames)
      .arg(c.rejectedSamples)
      .arg(c.lostSamples)
      .arg(c.badTextLines)
      .arg(m_disconnects);
}

}  // namespace footnav::link
