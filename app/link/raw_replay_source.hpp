// Replays an FNRAW1 raw capture (raw_capture.hpp) as a live byte source: the
// recorded chunks at their recorded pace (or `speed` times faster, 0 = as fast
// as possible), their connect/disconnect events as connectionChanged. The same
// decoders see the same bytes, so a capture reproduces its walk exactly.
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/raw_capture.hpp"

#include <QTimer>

#include <cstddef>

namespace footnav::link {

class RawReplaySource : public ByteSource {
  Q_OBJECT
 public:
  explicit RawReplaySource(QString path, double speed = 1.0, QObject* parent = nullptr);

  bool open() override;
  void close() override;
  [[nodiscard]] bool isOpen() const override { return m_open; }
  [[nodiscard]] QString description() const override;

  void setSpeed(double speed) { m_speed = std::max(0.0, speed); }
  [[nodiscard]] double speed() const { return m_speed; }
  /// Complete once finished() was emitted: was the capture cut short?
  [[nodiscard]] bool truncated() const { return m_capture.truncated; }
  [[nodiscard]] const RawCapture& capture() const { return m_capture; }

 private:
  void tick();

  QString m_path;
  double m_speed = 1.0;
  RawCapture m_capture;
  std::size_t m_next = 0;
  QTimer m_timer;
  bool m_open = false;
  bool m_connected = false;
  qint64 m_startUs = 0;        ///< host time at open
  qint64 m_firstRecordUs = 0;  ///< capture time of the first record
};

}  // namespace footnav::link
