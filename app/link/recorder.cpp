#include "app/link/recorder.hpp"

#include "app/link/byte_source.hpp"
#include "app/link/raw_capture.hpp"

#include <QDateTime>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace footnav::link {
namespace {

void appendNumber(QByteArray& out, double v, int precision, bool fixed) {
  if (!std::isfinite(v)) {
    out += "nan";
    return;
  }
  char buf[64];
  const auto res =
      fixed ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision)
            : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision);
  out.append(buf, static_cast<qsizetype>(res.ptr - buf));
}

QByteArray metaLine(const std::string& key, const std::string& value) {
  return "# " + QByteArray::fromStdString(key) + ": " + QByteArray::fromStdString(value) + '\n';
}

std::string joinDeviceInfo(const Metadata& info) {
  std::string out;
  for (const auto& [k, v] : info) {
    if (!out.empty()) out += ';';
    out += k + '=' + v;
  }
  return out;
}

qint64 monotonicMs() { return monotonicUs() / 1000; }

}  // namespace

QByteArray formatLogRow(const ImuSample& s, bool withMag, bool withSeq, double tOffset) {
  QByteArray row;
  row.reserve(160);
  appendNumber(row, s.t + tOffset, 6, true);
  for (const Vec3* v : {&s.acc, &s.gyr}) {
    for (int i = 0; i < 3; ++i) {
      row += ',';
      appendNumber(row, (*v)[i], 9, false);
    }
  }
  if (withMag) {
    for (int i = 0; i < 3; ++i) {
      row += ',';
      if (s.hasMag()) appendNumber(row, s.mag[i], 9, false);  // empty cell: no reading
    }
  }
  if (withSeq) {
    row += ',';
    if (s.hasSeq) row += QByteArray::number(static_cast<qulonglong>(s.seq));
  }
  row += '\n';
  return row;
}

QByteArray formatGapLine(const LinkGap& gap) {
  QByteArray line = "# gap: from_s=";
  appendNumber(line, gap.fromS, 6, true);
  line += ", to_s=";
  appendNumber(line, gap.toS, 6, true);
  line += ", lost_samples=" + QByteArray::number(static_cast<qulonglong>(gap.lost));
  if (gap.reanchored) {
    line += ", t_offset_s=";
    appendNumber(line, gap.offsetS, 6, true);
  }
  QString cause = gap.cause;
  cause.replace(QLatin1Char('\n'), QLatin1Char(' ')).replace(QLatin1Char('\r'), QLatin1Char(' '));
  if (!cause.isEmpty()) line += ", cause=" + cause.toUtf8();
  line += '\n';
  return line;
}

void LinkTimeBase::start(qint64 startUs) {
  *this = LinkTimeBase{};
  m_startUs = startUs;
}

void LinkTimeBase::disconnected(qint64 hostUs, const QString& cause) {
  if (m_down) return;  // one outage until samples come again
  m_down = true;
  m_cause = cause;
  if (!m_anchored) m_lastArrivalUs = hostUs;
}

std::optional<LinkGap> LinkTimeBase::take(std::span<const ImuSample> batch, qint64 arrivalUs,
                                          double rateHz) {
  if (batch.empty()) return std::nullopt;
  if (arrivalUs <= 0) arrivalUs = monotonicUs();
  for (std::size_t i = 1; i < batch.size(); ++i) {
    const double dt = batch[i].t - batch[i - 1].t;
    if (dt > 0) m_periodS = dt;
  }
  const double period = rateHz > 0 ? 1.0 / rateHz : m_periodS;
  const ImuSample& first = batch.front();
  const double span = batch.back().t - first.t;
  // The first sample of the batch arrived about `span` before its last byte.
  const double arrivedS = static_cast<double>(arrivalUs - m_startUs) * 1e-6 - span;
  std::optional<LinkGap> gap;
  if (!m_anchored) {
    m_offset = std::max(arrivedS, 0.0) - first.t;
    m_anchored = true;
  } else if (m_down) {
    LinkGap g;
    g.fromS = m_lastT;
    g.cause = m_cause;
    const double hostGapS = static_cast<double>(arrivalUs - m_lastArrivalUs) * 1e-6 - span;
    const double moduleGapS = first.t + m_offset - m_lastT;
    // The module's clock shows the outage (it ran on): kept, exact. It paused
    // or restarted: t follows the host clock across the outage.
    if (!(moduleGapS > 0.0) || moduleGapS < 0.5 * hostGapS) {
      m_offset = m_lastT + std::max(hostGapS, period > 0 ? period : 1e-3) - first.t;
      g.reanchored = true;
    }
    g.toS = first.t + m_offset;
    g.offsetS = m_offset;
    const double steps = period > 0 ? (g.toS - g.fromS) / period : 0.0;
    g.lost = steps > 1.5 ? static_cast<std::uint64_t>(std::llround(steps)) - 1 : 0;
    if (!g.reanchored && m_lastHasSeq && first.hasSeq && first.seq > m_lastSeq)
      g.lostBySeq = std::min<std::uint64_t>(g.lost, first.seq - m_lastSeq - 1);
    gap = g;
  }
  m_down = false;
  m_lastT = batch.back().t + m_offset;
  m_lastArrivalUs = arrivalUs;
  m_lastHasSeq = batch.back().hasSeq;
  m_lastSeq = batch.back().seq;
  return gap;
}

Recorder::Recorder(QObject* parent) : QObject(parent), m_flushTimer(this) {
  connect(&m_flushTimer, &QTimer::timeout, this, &Recorder::onFlushTimer);
}

Recorder::~Recorder() { stop(); }

bool Recorder::start(const RecorderConfig& cfg) {
  stop();
  m_cfg = cfg;
  m_cfg.flushIntervalMs = std::clamp(m_cfg.flushIntervalMs, 10, 1000);
  m_counters = {};
  m_headerWritten = false;
  m_startedUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  m_startUs = monotonicUs();
  m_time.start(m_startUs);
  bool ok = true;
  if (!m_cfg.logPath.isEmpty() && !m_log.open(m_cfg.logPath, QStringLiteral("walk log")))
    ok = false;
  if (!m_cfg.rawPath.isEmpty()) {
    if (m_raw.open(m_cfg.rawPath, QStringLiteral("raw capture"))) {
      Metadata header{{"format", "FNRAW1"},
                      {"source", m_cfg.sourceName.toStdString()},
                      {"started", m_startedUtc.toStdString()},
                      {"monotonic_us_at_start", std::to_string(m_startUs)}};
      for (const auto& kv : m_cfg.extraMeta) header.push_back(kv);
      m_raw.append(rawFileHeader(header));
    } else {
      ok = false;
    }
  }
  m_running = true;
  reportErrors();
  m_lastSyncMs = monotonicMs();
  m_flushTimer.start(m_cfg.flushIntervalMs);
  flush(false);  // the raw header is on disk before the first byte arrives
  return ok;
}

void Recorder::stop() {
  if (!m_running) return;
  m_flushTimer.stop();
  if (!m_headerWritten && m_log.isOpen()) writeLogHeader({}, 0.0, false, false);
  flush(true);
  m_log.close();
  m_raw.close();
  m_counters.logBytesDropped = m_log.bytesDropped();  // close() counts what it could not write
  m_counters.rawBytesDropped = m_raw.bytesDropped();
  reportErrors();
  m_running = false;
}

void Recorder::appendRaw(const QByteArray& data, qint64 hostTimeUs) {
  if (!m_running || data.isEmpty()) return;
  ++m_counters.rawChunks;
  m_counters.rawBytes += static_cast<std::uint64_t>(data.size());
  if (m_raw.isOpen()) m_raw.append(rawRecord(hostTimeUs, data));
}

void Recorder::appendEvent(const QString& text, qint64 hostTimeUs) {
  if (!m_running || !m_raw.isOpen()) return;
  m_raw.append(rawRecord(hostTimeUs, text.toUtf8(), true));
}

void Recorder::connectionChanged(bool connected, const QString& message, qint64 hostTimeUs) {
  if (!m_running) return;
  appendEvent(
      (connected ? QStringLiteral("connected: ") : QStringLiteral("disconnected: ")) + message,
      hostTimeUs);
  if (!connected) m_time.disconnected(hostTimeUs, message);
}

void Recorder::appendSamples(std::span<const ImuSample> samples, const Metadata& deviceInfo,
                             double rateHz, qint64 arrivalUs) {
  if (!m_running || samples.empty()) return;
  const std::optional<LinkGap> gap = m_time.take(samples, arrivalUs, rateHz);
  if (!m_headerWritten) {
    writeLogHeader(deviceInfo, rateHz, samples.front().hasMag(), samples.front().hasSeq);
  }
  if (gap) writeGap(*gap);
  const double offset = m_time.offset();
  for (const ImuSample& s : samples) writeRow(s, offset);
  m_counters.samples += samples.size();
}

void Recorder::writeGap(const LinkGap& gap) {
  m_log.append(formatGapLine(gap));
  ++m_counters.gaps;
  m_counters.gapLostSamples += gap.lost;
}

void Recorder::writeLogHeader(const Metadata& deviceInfo, double rateHz, bool withMag,
                              bool withSeq) {
  m_withMag = withMag;
  m_withSeq = withSeq;
  QByteArray h = "# footnav log v1\n";
  if (rateHz > 0) {
    QByteArray rate;
    appendNumber(rate, rateHz, 9, false);
    h += "# rate_hz: " + rate + '\n';
  }
  if (!deviceInfo.empty()) h += metaLine("device", joinDeviceInfo(deviceInfo));
  h += metaLine("started", m_startedUtc.toStdString());
  if (m_time.anchored()) {
    // t = module time + t_offset_s; t is seconds since the capture's
    // monotonic_us_at_start (the first sample at its arrival).
    QByteArray off;
    appendNumber(off, m_time.offset(), 6, true);
    h += "# t_offset_s: " + off + '\n';
    h += metaLine("monotonic_us_at_start", std::to_string(m_startUs));
  }
  if (!m_cfg.sourceName.isEmpty()) h += metaLine("source", m_cfg.sourceName.toStdString());
  for (const auto& [k, v] : m_cfg.extraMeta) h += metaLine(k, v);
  h += "t,ax,ay,az,gx,gy,gz";
  if (m_withMag) h += ",mx,my,mz";
  if (m_withSeq) h += ",seq";
  h += '\n';
  m_log.append(h);
  m_headerWritten = true;
}

void Recorder::writeRow(const ImuSample& s, double offset) {
  m_log.append(formatLogRow(s, m_withMag, m_withSeq, offset));
}

void Recorder::flush(bool sync) {
  if (!m_running) return;
  m_log.flush(sync);
  m_raw.flush(sync);
  ++m_counters.flushes;
  reportErrors();
}

RecorderCounters Recorder::counters() const {
  RecorderCounters c = m_counters;
  if (m_running) {
    c.logBytesDropped = m_log.bytesDropped();
    c.rawBytesDropped = m_raw.bytesDropped();
  }
  return c;
}

void Recorder::reportErrors() {
  for (DurableFile* f : {&m_log, &m_raw}) {
    const QString e = f->takeNewError();
    if (!e.isEmpty()) emit errorOccurred(e);
  }
}

void Recorder::onFlushTimer() {
  const qint64 now = monotonicMs();
  const bool sync = now - m_lastSyncMs >= m_cfg.syncIntervalMs;
  if (sync) m_lastSyncMs = now;
  flush(sync);
}

LogRecovery recoverLog(const QString& path) {
  LogRecovery rec;
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) {
    throw io::InputError(path.toStdString(), 0, "cannot open: " + f.errorString().toStdString());
  }
  QByteArray text = f.readAll();
  rec.fileBytes = text.size();
  const qsizetype lastNl = text.lastIndexOf('\n');
  if (lastNl + 1 < text.size()) {
    rec.truncatedLastLine = true;
    text.truncate(lastNl + 1);
  }
  rec.goodBytes = text.size();
  io::ReadOptions opts;
  opts.skipBadRows = true;
  rec.log = io::parseLog(std::string_view(text.constData(), static_cast<std::size_t>(text.size())),
                         path.toStdString(), opts);
  const double seconds =
      rec.log.samples.empty() ? 0.0 : rec.log.samples.back().t - rec.log.samples.front().t;
  rec.summary = QStringLiteral("%1: %2 samples (%3 s)")
                    .arg(path)
                    .arg(rec.log.samples.size())
                    .arg(seconds, 0, 'f', 3);
  rec.summary +=
      rec.truncatedLastLine
          ? QStringLiteral(
                ", the last line was cut short and is left out (good up to byte %1 of %2)")
                .arg(rec.goodBytes)
                .arg(rec.fileBytes)
          : QStringLiteral(", complete");
  if (rec.log.stats.badRows > 0) {
    rec.summary += QStringLiteral(", %1 damaged rows skipped").arg(rec.log.stats.badRows);
  }
  return rec;
}

}  // namespace footnav::link
