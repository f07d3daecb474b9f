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
#include <optional>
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

/// One outage of the link as the recorder writes it (docs/link.md "Outages"):
/// the last sample before it and the first after it, on the log's time base.
struct LinkGap {
  double fromS = 0.0;           ///< t of the last sample before the outage
  double toS = 0.0;             ///< t of the first sample after it
  std::uint64_t lost = 0;       ///< samples the outage held (from the rate)
  std::uint64_t lostBySeq = 0;  ///< of which the module's seq jump shows (a decoder counts those)
  bool reanchored = false;      ///< the module's clock did not show the outage: t re-anchored
  double offsetS = 0.0;         ///< log t - module t from here on
  QString cause;                ///< the disconnect's sentence
};

/// The log's time base (docs/link.md): t = module time + offset, the offset
/// chosen so that the first sample's t is its arrival on the host clock in
/// seconds since `startUs` (the raw capture's `monotonic_us_at_start`, so
/// the log and the capture share one time base). After an outage the module
/// clock is kept when it shows the outage (it ran on while the cable was
/// out); when it does not (it paused, or restarted from 0) the offset is set
/// again so the outage's host duration shows in t, as the nav's gap handling
/// needs. Used by the recorder, and by the window for its lost count.
class LinkTimeBase {
 public:
  void start(qint64 startUs);
  /// The link went down at `hostUs` (the next batch resumes after an outage).
  void disconnected(qint64 hostUs, const QString& cause);
  /// Takes a batch of decoded samples whose last byte arrived at `arrivalUs`;
  /// returns the outage it resumes after, if any. `rateHz` <= 0: the period
  /// is estimated from the samples.
  std::optional<LinkGap> take(std::span<const ImuSample> batch, qint64 arrivalUs, double rateHz);
  [[nodiscard]] bool anchored() const { return m_anchored; }
  [[nodiscard]] double offset() const { return m_offset; }  ///< s, log t - module t

 private:
  qint64 m_startUs = 0;
  bool m_anchored = false;
  double m_offset = 0.0;
  double m_lastT = 0.0;  ///< log t of the last sample taken
  qint64 m_lastArrivalUs = 0;
  std::uint64_t m_lastSeq = 0;
  bool m_lastHasSeq = false;
  double m_periodS = 0.0;  ///< last sample interval seen (module clock)
  bool m_down = false;
  QString m_cause;
};

struct RecorderCounters {
  std::uint64_t samples = 0;    ///< rows written to the log
  std::uint64_t rawChunks = 0;  ///< raw records appended
  std::uint64_t rawBytes = 0;   ///< payload bytes captured
  std::uint64_t flushes = 0;
  std::uint64_t logBytesDropped = 0;
  std::uint64_t rawBytesDropped = 0;
  std::uint64_t gaps = 0;            ///< outages written as `# gap:` lines
  std::uint64_t gapLostSamples = 0;  ///< samples those outages held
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
  /// The link came up or went down: an event "connected: ..." or
  /// "disconnected: ..." in the capture, and after a disconnect the next
  /// samples resume after a `# gap:` line in the log.
  void connectionChanged(bool connected, const QString& message, qint64 hostTimeUs);
  /// Decoded samples. The log header is written before the first batch, with
  /// `deviceInfo` as `# device:` and `rateHz` (when > 0) as `# rate_hz:`.
  /// `t` is written on the log's time base (LinkTimeBase): `arrivalUs` is when
  /// the last of them arrived (0: now).
  void appendSamples(std::span<const ImuSample> samples, const Metadata& deviceInfo, double rateHz,
                     qint64 arrivalUs = 0);
  /// Flushes both files now (with `sync`, to the disk).
  void flush(bool sync = false);

  [[nodiscard]] RecorderCounters counters() const;
  [[nodiscard]] const RecorderConfig& config() const { return m_cfg; }

 signals:
  /// A sentence for the user: a file could not be opened or written (said once per error).
  void errorOccurred(const QString& sentence);

 private:
  void writeLogHeader(const Metadata& deviceInfo, double rateHz, bool withMag, bool withSeq);
  void writeRow(const ImuSample& s, double offset);
  void writeGap(const LinkGap& gap);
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
  qint64 m_startUs = 0;
  LinkTimeBase m_time;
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
/// digits); `tOffset` is added to t.
[[nodiscard]] QByteArray formatLogRow(const ImuSample& s, bool withMag, bool withSeq,
                                      double tOffset = 0.0);
/// The `# gap: ...` line of an outage (log-format extension, docs/link.md).
[[nodiscard]] QByteArray formatGapLine(const LinkGap& gap);

}  // namespace footnav::link
