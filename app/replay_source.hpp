// The replay playhead over a processed walk: play, pause, speed, seek
// (docs/window.md, "Replay"). A file is processed whole when it opens (the
// pipeline is deterministic, so every epoch exists at once and seeking costs
// nothing); replay then moves this playhead, and the panels show the walk as
// it was at the playhead, the way they show a live walk at its newest sample.
#pragma once

#include <QElapsedTimer>

namespace footnav::app {

class ReplaySource {
 public:
  /// Speed that jumps to the end ("as fast as possible").
  static constexpr double kMaxSpeed = 0.0;

  /// Starts a walk spanning [start, end] seconds, paused at `end` (all shown).
  void reset(double start, double end);
  void play();
  void pause();
  /// Speed factor (0.25 .. 100), or kMaxSpeed.
  void setSpeed(double speed);
  void seek(double t);

  /// Playhead now (advances while playing; pauses itself at the end).
  [[nodiscard]] double position();
  [[nodiscard]] bool playing() const { return m_playing; }
  [[nodiscard]] double speed() const { return m_speed; }
  [[nodiscard]] double start() const { return m_start; }
  [[nodiscard]] double end() const { return m_end; }

 private:
  void advance();

  double m_start = 0.0;
  double m_end = 0.0;
  double m_position = 0.0;
  double m_speed = 1.0;
  bool m_playing = false;
  QElapsedTimer m_clock;
};

}  // namespace footnav::app
