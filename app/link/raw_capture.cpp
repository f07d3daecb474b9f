#include "app/link/raw_capture.hpp"

#include <QFileInfo>

#include <cstring>

namespace footnav::link {
namespace {

void putLe(QByteArray& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.append(static_cast<char>((v >> (8 * i)) & 0xFF));
}

std::uint64_t getLe(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

constexpr qint64 kRecordHead = 12;          // u64 time + u32 word
constexpr qint64 kMaxHeader = 1024 * 1024;  // a header is a few lines; more is not a capture

Metadata parseHeaderText(const QByteArray& text) {
  Metadata meta;
  for (const QByteArray& line : text.split('\n')) {
    const qsizetype colon = line.indexOf(':');
    if (line.isEmpty() || colon < 0) continue;
    meta.emplace_back(line.left(colon).trimmed().toStdString(),
                      line.mid(colon + 1).trimmed().toStdString());
  }
  return meta;
}

}  // namespace

QByteArray rawFileHeader(const Metadata& header) {
  QByteArray text;
  for (const auto& [k, v] : header) {
    text += QByteArray::fromStdString(k) + ": " + QByteArray::fromStdString(v) + '\n';
  }
  QByteArray out(kRawMagic, sizeof kRawMagic);
  putLe(out, static_cast<std::uint64_t>(text.size()), 4);
  out += text;
  return out;
}

QByteArray rawRecord(qint64 hostTimeUs, const QByteArray& bytes, bool event) {
  QByteArray out;
  out.reserve(kRecordHead + bytes.size());
  putLe(out, static_cast<std::uint64_t>(hostTimeUs), 8);
  std::uint32_t word = static_cast<std::uint32_t>(bytes.size()) & kRawMaxRecord;
  if (event) word |= kRawEventFlag;
  putLe(out, word, 4);
  out += bytes;
  return out;
}

bool RawCaptureReader::open(const QString& path) {
  m_file.setFileName(path);
  m_error.clear();
  if (!m_file.open(QIODevice::ReadOnly)) {
    m_error = QStringLiteral("%1: cannot open the raw capture: %2").arg(path, m_file.errorString());
    return false;
  }
  m_fileBytes = m_file.size();
  const QByteArray magic = m_file.read(sizeof kRawMagic);
  if (magic.size() != sizeof kRawMagic ||
      std::memcmp(magic.constData(), kRawMagic, sizeof kRawMagic) != 0) {
    m_error =
        QStringLiteral("%1: not a raw capture (the file does not start with FNRAW1)").arg(path);
    return false;
  }
  const QByteArray len = m_file.read(4);
  const qint64 n = len.size() == 4 ? static_cast<qint64>(getLe(len.constData(), 4)) : -1;
  if (n < 0 || n > kMaxHeader) {
    m_error = QStringLiteral("%1: the raw capture's header is cut short or damaged").arg(path);
    return false;
  }
  const QByteArray text = m_file.read(n);
  if (text.size() != n) {
    m_error = QStringLiteral("%1: the raw capture's header is cut short").arg(path);
    return false;
  }
  m_header = parseHeaderText(text);
  m_goodBytes = m_file.pos();
  return true;
}

std::optional<RawRecord> RawCaptureReader::next() {
  if (!m_file.isOpen() || m_atEnd) return std::nullopt;
  const QByteArray head = m_file.read(kRecordHead);
  if (head.isEmpty()) {
    m_atEnd = true;
    return std::nullopt;
  }
  const auto endTruncated = [this]() -> std::optional<RawRecord> {
    m_truncated = true;
    m_atEnd = true;
    return std::nullopt;
  };
  if (head.size() < kRecordHead) return endTruncated();
  RawRecord rec;
  rec.hostTimeUs = static_cast<qint64>(getLe(head.constData(), 8));
  const auto word = static_cast<std::uint32_t>(getLe(head.constData() + 8, 4));
  rec.event = (word & kRawEventFlag) != 0;
  const qint64 len = word & kRawMaxRecord;
  rec.data = m_file.read(len);
  if (rec.data.size() != len) return endTruncated();
  m_goodBytes = m_file.pos();
  ++m_records;
  if (m_firstTimeUs < 0) m_firstTimeUs = rec.hostTimeUs;
  m_lastTimeUs = rec.hostTimeUs;
  return rec;
}

QString RawCaptureReader::summary() const {
  const double seconds = m_firstTimeUs < 0 ? 0.0 : double(m_lastTimeUs - m_firstTimeUs) * 1e-6;
  QString s = QStringLiteral("%1: %2 records, %3 s of arrivals")
                  .arg(m_file.fileName())
                  .arg(m_records)
                  .arg(seconds, 0, 'f', 3);
  if (m_truncated) {
    s += QStringLiteral(
             ", truncated: the last record is cut short; the file is good up to byte %1 of %2")
             .arg(m_goodBytes)
             .arg(m_fileBytes);
  } else if (m_atEnd) {
    s += QStringLiteral(", complete");
  }
  return s;
}

QByteArray RawCapture::bytes() const {
  QByteArray all;
  for (const RawRecord& r : records) {
    if (!r.event) all += r.data;
  }
  return all;
}

RawCapture readRawCapture(const QString& path) {
  RawCapture cap;
  RawCaptureReader reader;
  if (!reader.open(path)) {
    cap.error = reader.error();
    return cap;
  }
  while (auto rec = reader.next()) cap.records.push_back(std::move(*rec));
  cap.header = reader.header();
  cap.truncated = reader.truncated();
  cap.goodBytes = reader.goodBytes();
  cap.fileBytes = reader.fileBytes();
  return cap;
}

}  // namespace footnav::link
