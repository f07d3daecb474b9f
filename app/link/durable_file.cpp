#include "app/link/durable_file.hpp"

#include <QFileInfo>

#include <fcntl.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>

namespace footnav::link {

QString fileErrorSentence(const QString& what, const QString& path, int err) {
  const QString folder = QFileInfo(path).absolutePath();
  switch (err) {
    case ENOSPC:
    case EDQUOT:
      return QStringLiteral(
                 "The disk is full: the %1 %2 cannot be written. Streaming continues; "
                 "free some space and the data held in memory is written.")
          .arg(what, path);
    case EACCES:
    case EPERM:
      return QStringLiteral(
                 "The folder %1 is not writable, so the %2 %3 cannot be written. "
                 "Streaming continues without it.")
          .arg(folder, what, path);
    case EROFS:
      return QStringLiteral(
                 "The folder %1 is on a read-only disk, so the %2 %3 cannot be "
                 "written. Streaming continues without it.")
          .arg(folder, what, path);
    case ENOENT:
    case ENOTDIR:
      return QStringLiteral(
                 "The folder %1 does not exist, so the %2 %3 cannot be written. "
                 "Streaming continues without it.")
          .arg(folder, what, path);
    default:
      return QStringLiteral("The %1 %2 cannot be written: %3. Streaming continues.")
          .arg(what, path, QString::fromLocal8Bit(std::strerror(err)));
  }
}

DurableFile::~DurableFile() { close(); }

bool DurableFile::open(const QString& path, const QString& what) {
  close();
  m_path = path;
  m_what = what;
  m_error.clear();
  m_lastErrno = 0;
  const QByteArray native = QFileInfo(path).absoluteFilePath().toLocal8Bit();
  m_fd = ::open(native.constData(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (m_fd < 0) {
    setError(errno, "open");
    return false;
  }
  return true;
}

void DurableFile::append(const QByteArray& data) { append(data.constData(), data.size()); }

void DurableFile::append(const char* data, qsizetype size) {
  if (m_fd < 0) {
    m_dropped += static_cast<std::uint64_t>(size);
    return;
  }
  if (m_pending.size() + size > kMaxPending) {
    m_dropped += static_cast<std::uint64_t>(size);
    return;
  }
  m_pending.append(data, size);
}

bool DurableFile::flush(bool sync) {
  if (m_fd < 0) return false;
  qsizetype done = 0;
  while (done < m_pending.size()) {
    const ssize_t n =
        ::write(m_fd, m_pending.constData() + done, static_cast<size_t>(m_pending.size() - done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      m_pending.remove(0, done);
      m_written += static_cast<std::uint64_t>(done);
      const int err = n < 0 ? errno : ENOSPC;
      const bool fresh = err != m_lastErrno;
      setError(err, "write");
      return !fresh;
    }
    done += n;
  }
  m_written += static_cast<std::uint64_t>(done);
  m_pending.clear();
  if (sync && ::fdatasync(m_fd) != 0 && errno != EINVAL && errno != EROFS) {
    const bool fresh = errno != m_lastErrno;
    setError(errno, "sync");
    return !fresh;
  }
  if (m_lastErrno != 0) {  // the disk took the data again
    m_lastErrno = 0;
    m_error.clear();
  }
  return true;
}

void DurableFile::close() {
  if (m_fd < 0) return;
  flush(true);
  if (!m_pending.isEmpty()) m_dropped += static_cast<std::uint64_t>(m_pending.size());
  m_pending.clear();
  ::close(m_fd);
  m_fd = -1;
}

QString DurableFile::takeNewError() {
  if (m_errorTaken) return {};
  m_errorTaken = true;
  return m_error;
}

void DurableFile::setError(int err, const char* /*during*/) {
  if (err == m_lastErrno && !m_error.isEmpty()) return;
  m_lastErrno = err;
  m_error = fileErrorSentence(m_what, m_path, err);
  m_errorTaken = false;
}

}  // namespace footnav::link
