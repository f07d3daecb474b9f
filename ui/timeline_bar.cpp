#include "ui/timeline_bar.hpp"

#include <QEvent>
#include <QIcon>

#include <algorithm>
#include <cmath>

namespace footnav::ui {

namespace {
constexpr int kSliderSteps = 10000;
}

TimelineBar::TimelineBar(QWidget* parent) : QToolBar(parent) {
  setObjectName(QStringLiteral("timelineBar"));
  setMovable(false);
  m_play = new QToolButton;
  m_play->setIcon(QIcon(QStringLiteral(":/footnav/icons/play.svg")));
  addWidget(m_play);
  connect(m_play, &QToolButton::clicked, this, [this] {
    if (m_playing) {
      emit pauseRequested();
    } else {
      emit playRequested();
    }
  });
  m_speed = new QComboBox;
  m_speed->setObjectName(QStringLiteral("speed"));
  // Their texts: retranslateUi, from the value.
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0, 10.0, 100.0}) m_speed->addItem(QString(), s);
  m_speed->addItem(QString(), app::ReplaySource::kMaxSpeed);
  m_speed->setCurrentIndex(2);
  addWidget(m_speed);
  connect(m_speed, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });
  m_slider = new QSlider(Qt::Horizontal);
  m_slider->setRange(0, kSliderSteps);
  m_slider->setMinimumWidth(300);
  addWidget(m_slider);
  connect(m_slider, &QSlider::sliderMoved, this, [this](int v) { emit scrubbed(timeOf(v)); });
  connect(m_slider, &QSlider::actionTriggered, this, [this](int action) {
    if (action != QAbstractSlider::SliderMove && action != QAbstractSlider::SliderNoAction) {
      emit scrubbed(timeOf(m_slider->sliderPosition()));
    }
  });
  m_time = new QLabel;
  m_time->setObjectName(QStringLiteral("cursorTime"));
  m_time->setMinimumWidth(150);
  m_time->setAlignment(Qt::AlignCenter);
  m_time->setStyleSheet(QStringLiteral("font-family:monospace;"));
  addWidget(m_time);
  m_live = new QToolButton;
  m_live->setObjectName(QStringLiteral("followLive"));
  m_live->setCheckable(true);
  // A widget in a QToolBar is shown and hidden through its action: the
  // toolbar's layout overrides the widget's own setVisible (the button stayed
  // on screen in a replay).
  m_liveAction = addWidget(m_live);
  connect(m_live, &QToolButton::clicked, this, [this] {
    m_live->setChecked(true);
    emit followLiveRequested();
  });
  retranslateUi();
}

void TimelineBar::changeEvent(QEvent* event) {
  QToolBar::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void TimelineBar::retranslateUi() {
  setWindowTitle(tr("Timeline"));  // also the View menu's toggle for the bar
  m_play->setToolTip(tr("Play / pause the replay (Space)"));
  for (int i = 0; i < m_speed->count(); ++i) {
    const double s = m_speed->itemData(i).toDouble();
    m_speed->setItemText(i, s == app::ReplaySource::kMaxSpeed ? tr("Max") : tr("%1×").arg(s));
  }
  m_speed->setToolTip(tr("Replay speed; Max shows the whole walk at once"));
  m_slider->setToolTip(tr("Scrub through the walk"));
  // A fixed size: its text changes every frame, and a label whose size may
  // change has the toolbar and with it the whole main window laid out again.
  // Wide enough for the longest time in this language.
  m_time->ensurePolished();
  m_time->setFixedSize(
      std::max(150, m_time->fontMetrics().horizontalAdvance(
                        tr("%1 / %2 s").arg(88888.88, 0, 'f', 2).arg(88888.88, 0, 'f', 2)) +
                        12),
      m_time->sizeHint().height());
  if (m_timeShown) showTime();
  m_live->setText(tr("● Live"));
  m_live->setToolTip(tr("Follow the newest sample"));
}

double TimelineBar::speed() const { return m_speed->currentData().toDouble(); }

double TimelineBar::timeOf(int value) const {
  return m_start + (m_end - m_start) * double(value) / kSliderSteps;
}

void TimelineBar::setStatus(const app::WorkerStatus& st) {
  m_replay = st.mode == app::WorkerStatus::Mode::Replay;
  const bool live = st.mode == app::WorkerStatus::Mode::Live;
  m_start = st.walkStart;
  m_end = std::max(st.walkEnd, st.walkStart + 1e-3);
  m_playing = m_replay && st.playing;
  m_play->setEnabled(m_replay);
  m_speed->setEnabled(m_replay);
  m_slider->setEnabled(m_replay || live);
  if (m_shownPlaying != int(m_playing)) {  // a new SVG icon is rendered again each time
    m_shownPlaying = int(m_playing);
    m_play->setIcon(QIcon(m_playing ? QStringLiteral(":/footnav/icons/pause.svg")
                                    : QStringLiteral(":/footnav/icons/play.svg")));
  }
  m_liveAction->setVisible(live);
}

void TimelineBar::setCursorTime(double t) {
  m_cursor = t;
  if (!m_slider->isSliderDown()) {
    const int v = static_cast<int>(std::lround((t - m_start) / (m_end - m_start) * kSliderSteps));
    m_slider->blockSignals(true);
    m_slider->setValue(std::clamp(v, 0, kSliderSteps));
    m_slider->blockSignals(false);
  }
  m_timeShown = true;
  showTime();
}

void TimelineBar::showTime() {
  // Live, the cursor follows samples newer than the last status's end: the
  // total is never shown below the time, and both to the same digits.
  m_time->setText(
      tr("%1 / %2 s").arg(m_cursor, 0, 'f', 2).arg(std::max(m_end, m_cursor), 0, 'f', 2));
}

void TimelineBar::setLiveFollowing(bool following) { m_live->setChecked(following); }

}  // namespace footnav::ui
