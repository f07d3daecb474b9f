#include "app/link/link_session.hpp"

#include "app/link/serial_source.hpp"

#include <stdexcept>

namespace footnav::link {

LinkProtocol linkProtocolFromString(const QString& s) {
  const QString v = s.trimmed().toLower();
  if (v == QLatin1String("fnb1") || v == QLatin1String("auto")) return LinkProtocol::Fnb1;
  if (v == QLatin1String("openshoe") || v == QLatin1String("oblu")) return LinkProtocol::OpenShoe;
  if (v == QLatin1String("x-imu3") || v == QLatin1String("ximu3")) return LinkProtocol::XImu3;
  throw std::invalid_argument("unknown protocol '" + s.toStdString() +
                              "' (use auto, fnb1, x-imu3 or openshoe)");
}

void LinkSession::useXImu3(const XImu3Settings& settings, bool talk) {
  if (m_protocol == LinkProtocol::XImu3) m_encoding = io::Encoding::XImu3;
  m_decoder = io::StreamDecoder(m_encoding, settings.decoderOptions());
  m_xHost.reset();
  if (!talk) return;
  m_xHost = std::make_unique<XImu3Host>(m_source, settings);
  connect(m_xHost.get(), &XImu3Host::finished, this, [this] {
    deliver();  // what waited for the answers goes to the recording now
    emit deviceInfoChanged();
  });
  connect(m_xHost.get(), &XImu3Host::problem, this, &LinkSession::problem);
}

void LinkSession::setProtocol(LinkProtocol p) {
  m_protocol = p;
  if (p == LinkProtocol::XImu3) {
    m_encoding = io::Encoding::XImu3;
    m_decoder = io::StreamDecoder(m_encoding);
  }
}

void LinkSession::useOpenShoe(const io::openshoe::DecoderOptions& opts) {
  m_protocol = LinkProtocol::OpenShoe;
  m_openShoe = io::openshoe::Decoder(opts);
}

void LinkSession::configure(const LinkOptions& options, bool talk) {
  setProtocol(options.protocol);
  if (options.protocol == LinkProtocol::OpenShoe) {
    useOpenShoe({});
  } else {
    useXImu3(options.xImu3, talk);
  }
}

void LinkSession::setRecorder(Recorder* recorder) {
  m_recorder = recorder;
  m_held.clear();  // held for the recorder that was
}

LinkSession::LinkSession(ByteSource* source, io::Encoding encoding, Recorder* recorder,
                         QObject* parent)
    : QObject(parent),
      m_source(source),
      m_recorder(recorder),
      m_encoding(encoding),
      m_decoder(encoding) {
  connect(m_source, &ByteSource::bytesArrived, this, &LinkSession::onBytes);
  connect(m_source, &ByteSource::connectionChanged, this, &LinkSession::onConnection);
}

void LinkSession::onBytes(const QByteArray& data, qint64 hostTimeUs) {
  if (m_recorder != nullptr) m_recorder->appendRaw(data, hostTimeUs);
  m_arrivalUs = hostTimeUs;
  m_bytes += static_cast<std::uint64_t>(data.size());
  const auto* p = reinterpret_cast<const std::uint8_t*>(data.constData());
  const std::span<const std::uint8_t> bytes(p, static_cast<std::size_t>(data.size()));
  if (m_protocol == LinkProtocol::OpenShoe) {
    m_openShoe.feed(bytes, m_batch, m_steps);
    for (const std::uint16_t n : m_openShoe.takePendingAcks()) {  // lossless mode
      const auto ack = io::openshoe::ackCommand(n);
      m_source->write(QByteArray(reinterpret_cast<const char*>(ack.data()),
                                 static_cast<qsizetype>(ack.size())));
      ++m_acksSent;
    }
  } else {
    m_decoder.feed(bytes, m_batch);
    if (m_xHost) m_xHost->afterFeed(m_decoder);
  }
  deliver();
}

void LinkSession::onConnection(bool connected, const QString& message) {
  if (!connected) ++m_disconnects;
  if (connected && m_xHost) {
    m_xHost->reset();  // a new connection: ask again (at once when the stream is forced x-IMU3)
    m_xHost->afterFeed(m_decoder);
  }
  if (m_recorder != nullptr) {
    m_recorder->connectionChanged(connected, message, monotonicUs());
    m_recorder->flush(!connected);  // a hang-up: everything so far goes to the disk now
  }
}

void LinkSession::finish() {
  if (m_protocol == LinkProtocol::OpenShoe) {
    m_openShoe.finish();
  } else {
    m_decoder.finish(m_batch);
  }
  m_holdForAnswers = false;
  deliver();
  if (m_recorder != nullptr) m_recorder->flush(true);
}

void LinkSession::stopStream() {
  auto* serial = qobject_cast<SerialSource*>(m_source);
  if (serial == nullptr || !serial->settings().startRateHz) return;
  serial->sendStop();
  serial->flushWrites(200);
}

double LinkSession::announcedRateHz() const {
  return m_protocol == LinkProtocol::OpenShoe ? 0.0 : m_decoder.announcedRateHz();
}

io::DecoderCounters LinkSession::counters() const {
  if (m_protocol != LinkProtocol::OpenShoe) return m_decoder.counters();
  const io::openshoe::DecoderCounters& c = m_openShoe.counters();
  io::DecoderCounters r;
  r.bytes = c.bytes;
  r.framesOk = c.packages;
  r.crcErrors = c.checksumErrors;
  r.bytesSkipped = c.bytesSkipped;
  r.samples = c.samples;
  r.rejectedSamples = c.rejectedSamples;
  r.lostSamples = c.lostPackages;
  return r;
}

void LinkSession::deliver() {
  if (m_decoder.deviceInfo().size() != m_infoSize) {
    m_infoSize = m_decoder.deviceInfo().size();
    emit deviceInfoChanged();
  }
  // The recording's header carries the x-IMU3's answers (serial number,
  // firmware): its samples wait for the start-up conversation (a few hundred ms).
  const bool hold = m_holdForAnswers && m_xHost && m_xHost->started() && !m_xHost->done();
  if (m_recorder != nullptr && !hold && !m_held.empty()) {
    m_recorder->appendSamples(m_held, m_decoder.deviceInfo(), m_decoder.announcedRateHz(),
                              m_heldArrivalUs);
    m_held.clear();
  }
  if (m_batch.empty()) return;
  m_samples += m_batch.size();
  if (m_recorder != nullptr) {
    if (m_protocol == LinkProtocol::OpenShoe) {
      m_recorder->appendSamples(m_batch, Metadata{{"protocol", "openshoe"}}, 0.0, m_arrivalUs);
    } else if (hold) {
      m_held.insert(m_held.end(), m_batch.begin(), m_batch.end());
      m_heldArrivalUs = m_arrivalUs;
    } else {
      m_recorder->appendSamples(m_batch, m_decoder.deviceInfo(), m_decoder.announcedRateHz(),
                                m_arrivalUs);
    }
  }
  if (m_sink) m_sink(m_batch);
  m_batch.clear();
}

QString LinkSession::countersLine() const {
  if (m_protocol == LinkProtocol::OpenShoe) {
    const io::openshoe::DecoderCounters& c = m_openShoe.counters();
    return QStringLiteral(
               "protocol=openshoe bytes=%1 packages=%2 samples=%3 steps=%4 checksum_errors=%5 "
               "bytes_skipped=%6 duplicate_packages=%7 unknown_payloads=%8 rejected_samples=%9 "
               "lost_samples=%10 acks_sent=%11 disconnects=%12")
        .arg(c.bytes)
        .arg(c.packages)
        .arg(c.samples)
        .arg(c.steps)
        .arg(c.checksumErrors)
        .arg(c.bytesSkipped)
        .arg(c.duplicatePackages)
        .arg(c.unknownPayloads)
        .arg(c.rejectedSamples)
        .arg(c.lostPackages)
        .arg(m_acksSent)
        .arg(m_disconnects);
  }
  if (const io::ximu3::Decoder* x = m_decoder.xImu3()) {
    const io::ximu3::Counters& c = x->counters();
    return QStringLiteral(
               "protocol=x-imu3 form=%1 bytes=%2 frames=%3 inertial=%4 magnetometer=%5 "
               "other_known=%6 commands=%7 bad_json=%8 unknown_id=%9 bad_length=%10 "
               "bad_escape=%11 ascii_parse_error=%12 overrun=%13 samples=%14 lost_samples=%15 "
               "lost_magnetometer=%16 rejected_samples=%17 time_discontinuities=%18 "
               "clipped_samples=%19 answers=%20 disconnects=%21")
        .arg(QString::fromStdString(metaValue(x->deviceInfo(), "form", "none")))
        .arg(c.bytes)
        .arg(c.frames)
        .arg(c.inertial)
        .arg(c.magnetometer)
        .arg(c.otherKnown)
        .arg(c.commands)
        .arg(c.badJson)
        .arg(c.unknownId)
        .arg(c.badLength)
        .arg(c.badEscape)
        .arg(c.asciiParseError)
        .arg(c.overrun)
        .arg(c.samples)
        .arg(c.lostSamples)
        .arg(c.lostMagnetometer)
        .arg(c.rejectedSamples)
        .arg(c.timeDiscontinuities)
        .arg(c.clippedSamples)
        .arg(m_xHost ? m_xHost->answered() : 0)
        .arg(m_disconnects);
  }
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
