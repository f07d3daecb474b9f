// Lossless recording of one connection (issue 4, "Recording"): the raw bytes
// as received (FNRAW1, raw_capture.hpp) and the decoded samples as a footnav
// CSV v1 walk log (log-format.md section 1) with the device's metadata.
// Both files are flushed to the kernel every flushIntervalMs (<= 1 s) and
// synced to the disk once a second, so `kill -9` loses nothing written
// before the last flush and a power cut at most about a second. A write
// error is said once, in words, and the stream is never held up by it.
#pragma once

#include "app/link/durable_file.hpp"
#include "nav/io/log_io.hpp"
#include "nav/types.hpp"

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <span>

namespace footnav::link {

struct RecorderConfig {
  QString logPath;            ///< footnav CSV v1; empty = no sample log
  QString rawPath;            ///< FNRAW1 capture; empty = no raw capture
  QString sourceName;         ///< "/dev/ttyACM0 (FM9, 1234:5678)" for the metadata
  Metadata extraMeta;         ///< more `# key: value` lines for the log header
  int flushIntervalMs = 250;  ///< kernel flush cadence (must stay <= 1000)
  int syncIntervalMs = 1000;  ///< fdatasync cadence
};

struct RecorderCounters {
  std::uint64_t samples = 0;    ///< rows written to the log
  std::uint64_t rawChunks = 0;  ///< raw records appended
  std::uint64_t rawBytes = 0;   ///< payload bytes captured
  std::uint64_t flushes = 0;
  std::uint64_t logBytesDropped = 0;
  std::uint64_t rawBytesDropped = 0;
};

class Recorder : public QObject {
  Q_OBJECT
 public:
  explicit Recorder(QObject* parent = nullptr);
  ~Recorder() override;

  /// Opens the files. Returns false when one could not be opened (errorOccurred
  /// said why); the other file, and the stream, carry on.
  bool start(const RecorderConfig& cfg);
  /// Final flush, sync and close. Writes the log header if no sample came.
  void stop();
  [[nodiscard]] bool isRecording() const { return m_running; }

  /// Bytes as received, with the host's monotonic arrival time (us).
  void appendRaw(const QByteArray& data, qint64 hostTimeUs);
  /// An event in the raw capture (connected, disconnected, ...).
  void appendEvent(const QString& text, qint64 hostTimeUs);
  /// Decoded samples. The log header is written before the first batch, with
  /// `deviceInfo` as `# device:` and `rateHz` (when > 0) as `# rate_hz:`.
  void appendSamples(std::span<const ImuSample> samples, const Metadata& deviceInfo, double rateHz);
  /// Flushes both files now (with `sync`, to the disk).
  void flush(bool sync = false);

  [[nodiscard]] RecorderCounters counters() const;
  [[nodiscard]] const RecorderConfig& config() const { return m_cfg; }

 signals:
  /// A sentence for the user: a file could not be opened or written (said once per error).
  void errorOccurred(const QString& sentence);

 private:
  void writeLogHeader(const Metadata& deviceInfo, double rateHz, bool withMag, bool withSeq);
  void writeRow(const ImuSample& s);
  void reportErrors();
  void onFlushTimer();

  RecorderConfig m_cfg;
  DurableFile m_log;
  DurableFile m_raw;
  QTimer m_flushTimer;
  qint64 m_lastSyncMs = 0;
  bool m_running = false;
  bool m_headerWritten = false;
  bool m_withMag = false;
  bool m_withSeq = false;
  QString m_startedUtc;
  RecorderCounters m_counters;
};

/// What a recorded walk log holds after a crash: readLog on every complete line
/// (a last line without its newline was cut by the crash and is left out).
struct LogRecovery {
  io::WalkLog log;
  bool truncatedLastLine = false;
  qint64 goodBytes = 0;  ///< bytes up to the last complete line
  qint64 fileBytes = 0;
  QString summary;  ///< "rec.csv: 1234 samples (12.3 s), last line cut short and left out"
};
/// Reads `path` as it was left (throws io::InputError for a file that is not a log at all).
[[nodiscard]] LogRecovery recoverLog(const QString& path);

/// Formats a sample row as the recorder writes it (t with 6 decimals, the rest 9 significant
/// digits).
[[nodiscard]] QByteArray formatLogRow(const ImuSample& s, bool withMag, bool withSeq);

}  // namespace footnav::link
