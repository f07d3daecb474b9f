// An append-only file that never blocks the stream on a write error: data is
// buffered in memory, written at flush(), and an error (disk full, folder not
// writable) becomes one sentence for the user while the caller keeps going.
// POSIX write()/fdatasync() so that what flush() wrote survives `kill -9`
// and what sync wrote survives a power cut.
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>

namespace footnav::link {

class DurableFile {
 public:
  /// Data kept in memory while the disk refuses it; beyond this it is dropped and counted.
  static constexpr qsizetype kMaxPending = 64 * 1024 * 1024;

  DurableFile() = default;
  ~DurableFile();
  DurableFile(const DurableFile&) = delete;
  DurableFile& operator=(const DurableFile&) = delete;

  /// Creates (truncates) `path`. On failure errorSentence() says why; returns false.
  bool open(const QString& path, const QString& what);
  [[nodiscard]] bool isOpen() const { return m_fd >= 0; }
  void append(const QByteArray& data);
  void append(const char* data, qsizetype size);
  /// Writes what is pending; with `sync`, also fdatasync(). Returns false when
  /// a new error occurred (errorSentence() is then fresh, see takeNewError()).
  bool flush(bool sync);
  /// Final flush, fsync and close.
  void close();

  [[nodiscard]] const QString& path() const { return m_path; }
  [[nodiscard]] bool hasError() const { return !m_error.isEmpty(); }
  [[nodiscard]] const QString& errorSentence() const { return m_error; }
  /// Returns the error sentence once per distinct error, then empty.
  [[nodiscard]] QString takeNewError();
  [[nodiscard]] std::uint64_t bytesWritten() const { return m_written; }
  [[nodiscard]] std::uint64_t bytesDropped() const { return m_dropped; }
  [[nodiscard]] qsizetype bytesPending() const { return m_pending.size(); }

 private:
  void setError(int err, const char* during);

  int m_fd = -1;
  QString m_path;
  QString m_what;
  QByteArray m_pending;
  QString m_error;
  int m_lastErrno = 0;
  bool m_errorTaken = true;
  std::uint64_t m_written = 0;
  std::uint64_t m_dropped = 0;
};

/// A sentence for an errno met while writing `path` ("The disk is full ...").
[[nodiscard]] QString fileErrorSentence(const QString& what, const QString& path, int err);

}  // namespace footnav::link
