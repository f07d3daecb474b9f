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

QByteArray formatLogRow(const ImuSample& s, bool withMag, bool withSeq) {
  QByteArray row;
  row.reserve(160);
  appendNumber(row, s.t, 6, true);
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
  bool ok = true;
  if (!m_cfg.logPath.isEmpty() && !m_log.open(m_cfg.logPath, QStringLiteral("walk log")))
    ok = false;
  if (!m_cfg.rawPath.isEmpty()) {
    if (m_raw.open(m_cfg.rawPath, QStringLiteral("raw capture"))) {
      Metadata header{{"format", "FNRAW1"},
                      {"source", m_cfg.sourceName.toStdString()},
                      {"started", m_startedUtc.toStdString()},
                      {"monotonic_us_at_start", std::to_string(monotonicUs())}};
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

void Recorder::appendSamples(std::span<const ImuSample> samples, const Metadata& deviceInfo,
                             double rateHz) {
  if (!m_running || samples.empty()) return;
  if (!m_headerWritten) {
    writeLogHeader(deviceInfo, rateHz, samples.front().hasMag(), samples.front().hasSeq);
  }
  for (const ImuSample& s : samples) writeRow(s);
  m_counters.samples += samples.size();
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
  if (!m_cfg.sourceName.isEmpty()) h += metaLine("source", m_cfg.sourceName.toStdString());
  for (const auto& [k, v] : m_cfg.extraMeta) h += metaLine(k, v);
  h += "t,ax,ay,az,gx,gy,gz";
  if (m_withMag) h += ",mx,my,mz";
  if (m_withSeq) h += ",seq";
  h += '\n';
  m_log.append(h);
  m_headerWritten = true;
}

void Recorder::writeRow(const ImuSample& s) { m_log.append(formatLogRow(s, m_withMag, m_withSeq)); }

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
