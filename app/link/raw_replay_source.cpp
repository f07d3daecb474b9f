#include "app/link/raw_replay_source.hpp"

#include <algorithm>

namespace footnav::link {
namespace {
constexpr qsizetype kFastBatchBytes = 64 * 1024;  // speed 0: at most this per tick
}

RawReplaySource::RawReplaySource(QString path, double speed, QObject* parent)
    : ByteSource(parent), m_path(std::move(path)), m_speed(std::max(0.0, speed)), m_timer(this) {
  m_timer.setTimerType(Qt::PreciseTimer);
  connect(&m_timer, &QTimer::timeout, this, &RawReplaySource::tick);
}

QString RawReplaySource::description() const {
  return QStringLiteral("raw capture %1").arg(m_path);
}

bool RawReplaySource::open() {
  close();
  m_capture = readRawCapture(m_path);
  if (!m_capture.error.isEmpty()) {
    emit errorOccurred(m_capture.error);
    return false;
  }
  if (m_capture.truncated) {
    emit errorOccurred(QStringLiteral("%1 was cut short (a crash or power cut while recording): "
                                      "replaying its %2 complete records.")
                           .arg(m_path)
                           .arg(m_capture.records.size()));
  }
  m_next = 0;
  m_open = true;
  m_connected = true;
  m_startUs = monotonicUs();
  m_firstRecordUs = m_capture.records.empty() ? 0 : m_capture.records.front().hostTimeUs;
  emit connectionChanged(true, QStringLiteral("Replaying %1.").arg(description()));
  m_timer.start(5);
  return true;
}

void RawReplaySource::close() {
  if (!m_open) return;
  m_timer.stop();
  m_open = false;
  if (m_connected) emit connectionChanged(false, QStringLiteral("Closed %1.").arg(description()));
  m_connected = false;
}

void RawReplaySource::tick() {
  const qint64 now = monotonicUs();
  const double due = m_speed > 0 ? double(now - m_startUs) * m_speed : 0.0;
  QByteArray batch;
  while (m_next < m_capture.records.size()) {
    const RawRecord& r = m_capture.records[m_next];
    if (m_speed > 0 && double(r.hostTimeUs - m_firstRecordUs) > due) break;
    if (m_speed <= 0 && batch.size() >= kFastBatchBytes) break;
    ++m_next;
    if (!r.event) {
      batch += r.data;
      continue;
    }
    // An event of the recording: deliver the bytes before it, then the event.
    if (!batch.isEmpty()) emit bytesArrived(batch, now);
    batch.clear();
    const QString text = QString::fromUtf8(r.data);
    const bool connected = !text.startsWith(QLatin1String("disconnected"));
    if (connected != m_connected) {
      m_connected = connected;
      emit connectionChanged(connected, QStringLiteral("Recorded: %1").arg(text));
    }
  }
  if (!batch.isEmpty()) emit bytesArrived(batch, now);
  if (m_next >= m_capture.records.size()) {
    m_timer.stop();
    emit finished();
  }
}

}  // namespace footnav::link
