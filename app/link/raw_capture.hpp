// FNRAW1: the raw-byte capture container (docs/link.md, "Raw capture").
//
//   file    := magic header record*
//   magic   := "FNRAW1\n\0" (8 bytes)
//   header  := u32 n, n bytes UTF-8 "key: value\n" lines (source, started, ...)
//   record  := u64 host_time_us, u32 word, payload
//   word    := bit 31 set: an event (payload is a UTF-8 sentence: connected,
//              disconnected, ...); else the payload is bytes as received.
//              Bits 0..30: payload length.
// All integers little-endian. host_time_us is the host's monotonic clock at
// arrival (the header's `monotonic_us_at_start` ties it to `started`).
#pragma once

#include "nav/types.hpp"

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace footnav::link {

inline constexpr char kRawMagic[8] = {'F', 'N', 'R', 'A', 'W', '1', '\n', '\0'};
inline constexpr std::uint32_t kRawEventFlag = 0x80000000u;
inline constexpr std::uint32_t kRawMaxRecord = 0x7FFFFFFFu;

/// Serialises the parts of a capture (the writer appends them to a DurableFile).
[[nodiscard]] QByteArray rawFileHeader(const Metadata& header);
[[nodiscard]] QByteArray rawRecord(qint64 hostTimeUs, const QByteArray& bytes, bool event = false);

struct RawRecord {
  qint64 hostTimeUs = 0;
  bool event = false;
  QByteArray data;  ///< bytes as received, or the event's sentence
};

/// Reads a capture record by record. A file cut short (crash, power cut) ends
/// with a truncated record: next() stops there and truncated() says so; every
/// complete record before it is returned.
class RawCaptureReader {
 public:
  /// Opens and reads the header. On failure error() names the file and the problem.
  bool open(const QString& path);
  [[nodiscard]] std::optional<RawRecord> next();

  [[nodiscard]] const Metadata& header() const { return m_header; }
  [[nodiscard]] const QString& error() const { return m_error; }
  [[nodiscard]] bool truncated() const { return m_truncated; }
  [[nodiscard]] bool atEnd() const { return m_atEnd; }
  /// Bytes of the file covered by complete records (including the header).
  [[nodiscard]] qint64 goodBytes() const { return m_goodBytes; }
  [[nodiscard]] qint64 fileBytes() const { return m_fileBytes; }
  [[nodiscard]] std::uint64_t records() const { return m_records; }
  /// "capture.raw: 1234 records, 56 s of arrivals, complete" or "... truncated after byte N".
  [[nodiscard]] QString summary() const;

 private:
  QFile m_file;
  Metadata m_header;
  QString m_error;
  bool m_truncated = false;
  bool m_atEnd = false;
  qint64 m_goodBytes = 0;
  qint64 m_fileBytes = 0;
  std::uint64_t m_records = 0;
  qint64 m_firstTimeUs = -1;
  qint64 m_lastTimeUs = -1;
};

/// Everything in a capture at once (tests, small files).
struct RawCapture {
  Metadata header;
  std::vector<RawRecord> records;
  bool truncated = false;
  qint64 goodBytes = 0;
  qint64 fileBytes = 0;
  QString error;  ///< non-empty when the file could not be read at all
  /// Concatenated data bytes (no events): what the decoder saw.
  [[nodiscard]] QByteArray bytes() const;
};
[[nodiscard]] RawCapture readRawCapture(const QString& path);

}  // namespace footnav::link
