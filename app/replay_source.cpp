#include "app/replay_source.hpp"

#include <algorithm>

namespace footnav::app {

void ReplaySource::reset(double start, double end) {
  m_start = start;
  m_end = std::max(start, end);
  m_position = m_end;
  m_playing = false;
}

void ReplaySource::advance() {
  if (!m_playing) return;
  const double elapsed = static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
  m_clock.restart();
  if (m_speed == kMaxSpeed) {
    m_position = m_end;
  } else {
    m_position += elapsed * m_speed;
  }
  if (m_position >= m_end) {
    m_position = m_end;
    m_playing = false;
  }
}

void ReplaySource::play() {
  if (m_playing) return;
  if (m_position >= m_end) m_position = m_start;  // play from the start after the end
  m_playing = true;
  m_clock.restart();
}

void ReplaySource::pause() {
  advance();
  m_playing = false;
}

void ReplaySource::setSpeed(double speed) {
  advance();
  m_speed = speed == kMaxSpeed ? kMaxSpeed : std::clamp(speed, 0.01, 1000.0);
}

void ReplaySource::seek(double t) {
  advance();
  m_position = std::clamp(t, m_start, m_end);
  m_clock.restart();
}

double ReplaySource::position() {
  advance();
  return m_position;
}

}  // namespace footnav::app
