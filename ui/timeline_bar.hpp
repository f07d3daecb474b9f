// The timeline: play/pause, speed (0.25x to as fast as possible), a scrub
// slider over the walk, the cursor time, and "Live" to follow the newest
// sample again after the cursor was pinned. A language change re-sets every
// text it owns in place (retranslateUi), keeping position, speed and state.
#pragma once

#include "app/worker.hpp"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QToolBar>
#include <QToolButton>

namespace footnav::ui {

class TimelineBar : public QToolBar {
  Q_OBJECT
 public:
  explicit TimelineBar(QWidget* parent = nullptr);
  void setStatus(const app::WorkerStatus& status);
  /// Shows the cursor (slider position and label) without emitting scrubbed.
  void setCursorTime(double t);
  void setLiveFollowing(bool following);
  [[nodiscard]] QSlider* slider() const { return m_slider; }
  [[nodiscard]] QToolButton* playButton() const { return m_play; }
  [[nodiscard]] double speed() const;

 signals:
  void playRequested();
  void pauseRequested();
  void speedChanged(double speed);
  void scrubbed(double t);
  void followLiveRequested();

 protected:
  /// QEvent::LanguageChange (installTranslations): retranslateUi().
  void changeEvent(QEvent* event) override;

 private:
  [[nodiscard]] double timeOf(int value) const;
  /// Every text and tooltip of the bar in the installed language (the speed
  /// items by their value, the cursor time from m_cursor); the constructor
  /// calls it too.
  void retranslateUi();
  void showTime();

  QToolButton* m_play;
  QComboBox* m_speed;
  QSlider* m_slider;
  QLabel* m_time;
  QToolButton* m_live;
  QAction* m_liveAction = nullptr;  ///< the toolbar's action for m_live
  double m_start = 0.0, m_end = 1.0, m_cursor = 0.0;
  bool m_timeShown = false;  ///< setCursorTime was called (the time label has a text)
  bool m_playing = false;
  bool m_replay = false;
  int m_shownPlaying = -1;  ///< what the play button's icon shows (-1: not set yet)
};

}  // namespace footnav::ui
