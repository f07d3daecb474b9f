#include "ui/floor_plan_panel.hpp"

#include "ui/theme.hpp"

#include <QEvent>
#include <QHBoxLayout>
#include <QSignalBlocker>
#include <QVBoxLayout>

namespace footnav::ui {

namespace {
QString swatchStyle(const QColor& c) {
  return QStringLiteral("QCheckBox{color:%1;font-weight:bold;}").arg(c.darker(110).name());
}
}  // namespace

FloorPlanPanel::FloorPlanPanel(QWidget* parent) : Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* bar = new QHBoxLayout;
  bar->setSpacing(10);
  m_view = new FloorPlanView;
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    auto* box = new QCheckBox(theme::estimatorLabel(e));
    box->setChecked(true);
    box->setStyleSheet(swatchStyle(theme::estimatorColor(e)));
    connect(box, &QCheckBox::toggled, this, [this, e](bool on) { m_view->setTrackVisible(e, on); });
    m_tracks[e] = box;
    bar->addWidget(box);
  }
  m_truth = new QCheckBox;
  m_truth->setChecked(true);
  m_truth->setStyleSheet(swatchStyle(theme::truthColor()));
  connect(m_truth, &QCheckBox::toggled, m_view, &FloorPlanView::setTruthVisible);
  m_footfalls = new QCheckBox;
  m_footfalls->setChecked(true);
  connect(m_footfalls, &QCheckBox::toggled, m_view, &FloorPlanView::setFootfallsVisible);
  m_image = new QCheckBox;
  m_image->setChecked(true);
  connect(m_image, &QCheckBox::toggled, m_view, &FloorPlanView::setImageVisible);
  for (QWidget* w : {static_cast<QWidget*>(m_truth), static_cast<QWidget*>(m_footfalls),
                     static_cast<QWidget*>(m_image)}) {
    bar->addWidget(w);
  }
  bar->addStretch(1);
  m_position = new QLabel;
  m_position->setStyleSheet(QStringLiteral("color:#555; font-family:monospace;"));
  bar->addWidget(m_position);
  m_follow = new QToolButton;
  m_follow->setObjectName(QStringLiteral("follow"));
  m_follow->setCheckable(true);
  connect(m_follow, &QToolButton::toggled, m_view, &FloorPlanView::setFollow);
  connect(m_view, &FloorPlanView::followChanged, m_follow, &QToolButton::setChecked);
  m_fit = new QToolButton;
  m_fit->setObjectName(QStringLiteral("fit"));
  connect(m_fit, &QToolButton::clicked, m_view, [this] {
    m_view->setFollow(false);
    m_view->fitAll();
  });
  m_dismissBefore = new QToolButton;
  m_dismissBefore->setObjectName(QStringLiteral("dismissBefore"));
  m_dismissBefore->hide();
  connect(m_dismissBefore, &QToolButton::clicked, this, &FloorPlanPanel::dismissBefore);
  bar->addWidget(m_dismissBefore);
  bar->addWidget(m_follow);
  bar->addWidget(m_fit);
  layout->addLayout(bar);
  // The map estimator's row (issue 14).
  auto* mapBar = new QHBoxLayout;
  mapBar->setSpacing(10);
  m_mapBox = new QCheckBox;
  m_mapBox->setChecked(true);
  m_mapBox->setStyleSheet(swatchStyle(theme::mapColor()));
  connect(m_mapBox, &QCheckBox::toggled, m_view, &FloorPlanView::setMapVisible);
  m_walls = new QCheckBox;
  connect(m_walls, &QCheckBox::toggled, m_view, &FloorPlanView::setWallsVisible);
  m_threshold = new QSpinBox;
  m_threshold->setRange(1, 255);
  m_threshold->setValue(128);
  m_threshold->setKeyboardTracking(false);
  connect(m_threshold, &QSpinBox::valueChanged, this, [this](int v) {
    m_walls->setChecked(true);  // show what the new threshold makes walls
    emit wallThresholdChanged(v);
  });
  m_setStart = new QToolButton;
  m_setStart->setObjectName(QStringLiteral("setStart"));
  m_setStart->setCheckable(true);
  connect(m_setStart, &QToolButton::toggled, m_view, &FloorPlanView::setStartMode);
  connect(m_view, &FloorPlanView::startModeChanged, m_setStart, &QToolButton::setChecked);
  m_mapReadout = new QLabel;
  m_mapReadout->setObjectName(QStringLiteral("mapReadout"));
  m_mapReadout->setStyleSheet(QStringLiteral("color:#555; font-family:monospace;"));
  mapBar->addWidget(m_mapBox);
  mapBar->addWidget(m_walls);
  mapBar->addWidget(m_threshold);
  mapBar->addWidget(m_setStart);
  mapBar->addStretch(1);
  mapBar->addWidget(m_mapReadout);
  layout->addLayout(mapBar);
  layout->addWidget(m_view, 1);
  connect(m_view, &FloorPlanView::cursorRequested, this, &Panel::cursorRequested);
  retranslateUi();
}

void FloorPlanPanel::changeEvent(QEvent* event) {
  Panel::changeEvent(event);
  if (event->type() == QEvent::LanguageChange) retranslateUi();
}

void FloorPlanPanel::retranslateUi() {
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    m_tracks[e]->setToolTip(tr("Show the %1 track").arg(theme::estimatorLabel(e)));
  }
  m_truth->setText(tr("Truth"));
  m_footfalls->setText(tr("Footfalls"));
  m_image->setText(tr("Plan"));
  m_image->setToolTip(tr("Show the floor-plan image"));
  m_follow->setText(tr("Follow"));
  m_follow->setToolTip(tr("Keep the current position in the centre"));
  m_fit->setText(tr("Fit"));
  m_fit->setToolTip(tr("Show the whole walk (double-click the plan does the same)"));
  m_dismissBefore->setText(tr("Dismiss before"));
  m_dismissBefore->setToolTip(tr("Hide the faint tracks of the run before the last Apply"));
  m_mapBox->setText(tr("Map"));
  m_mapBox->setToolTip(tr("Show the map estimator's track (held on the plan by its walls)"));
  m_walls->setText(tr("Walls"));
  m_walls->setToolTip(
      tr("Show the walls the map estimator uses (plan pixels darker than the "
         "threshold)"));
  {
    const QSignalBlocker block(m_threshold);  // the prefix, not the value, changes
    m_threshold->setPrefix(tr("below "));
  }
  m_threshold->setToolTip(tr("Wall threshold: plan pixels with a grey level below this are walls"));
  m_setStart->setText(tr("Set start"));
  m_setStart->setToolTip(
      tr("Press where the walk starts on the plan and drag its walking "
         "direction (Escape cancels)"));
  updateMapReadout();
  updatePosition();
}

void FloorPlanPanel::setBeforeTracks(const std::array<QPolygonF, kEstimatorCount>& tracks) {
  m_view->setBeforeTracks(tracks);
  m_dismissBefore->setVisible(m_view->hasBeforeTracks());
}

void FloorPlanPanel::dismissBefore() {
  setBeforeTracks({});
  emit beforeDismissed();
}

void FloorPlanPanel::setWallThreshold(int threshold) {
  const QSignalBlocker block(m_threshold);
  m_threshold->setValue(threshold);
}

void FloorPlanPanel::updateMapReadout() {
  const std::optional<app::MapRec> r = m_view->mapAtCursor();
  if (!r) {
    m_mapReadout->setText(m_state.run && m_state.run->map.active.load()
                              ? tr("map: waiting for the first stride")
                              : QString());
    return;
  }
  const app::MapSnapshot& s = m_view->mapSnapshot();
  QString text = tr("map %1  ±%2 m  %3/%4 particles")
                     .arg(m_view->mapSmoothed() ? tr("(smoothed)") : tr("(live)"))
                     .arg(r->spread, 0, 'f', 2)
                     .arg(r->alive)
                     .arg(s.total);
  if (s.reinits > 0) text += tr("  lost %n×", "", static_cast<int>(s.reinits));
  m_mapReadout->setText(text);
}

void FloorPlanPanel::refresh(const ViewState& state) {
  m_state = state;
  m_view->setState(state);
  setCursorTime(state.cursor);
}

void FloorPlanPanel::setCursorTime(double t) {
  m_cursor = t;
  m_view->setCursorTime(t);
  updateMapReadout();
  updatePosition();
}

void FloorPlanPanel::updatePosition() {
  if (!m_state.run || m_state.epochs == 0) {
    m_position->clear();
    return;
  }
  const app::EpochRec& e = m_state.run->epochs[m_state.epochAt(m_cursor)];
  const auto& o = e.est[2];
  m_position->setText(tr("OEKF  x %1  y %2 m  yaw %3°")
                          .arg(o.p[0], 0, 'f', 2)
                          .arg(o.p[1], 0, 'f', 2)
                          .arg(o.rpyDeg[2], 0, 'f', 0));
}

}  // namespace footnav::ui
