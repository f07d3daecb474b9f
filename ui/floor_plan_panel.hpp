// Dock 4, floor plan: the canvas and its toggles (each track, truth,
// footfalls, plan image, follow, fit).
#pragma once

#include "ui/floor_plan_view.hpp"
#include "ui/panel.hpp"

#include <QCheckBox>
#include <QLabel>
#include <QToolButton>

#include <array>

namespace footnav::ui {

class FloorPlanPanel : public Panel {
  Q_OBJECT
 public:
  explicit FloorPlanPanel(QWidget* parent = nullptr);
  void refresh(const ViewState& state) override;
  void setCursorTime(double t) override;
  [[nodiscard]] FloorPlanView* view() const { return m_view; }
  [[nodiscard]] QCheckBox* trackToggle(std::size_t e) const { return m_tracks.at(e); }
  /// The previous run's tracks, faint, with a "Dismiss before" button while shown.
  void setBeforeTracks(const std::array<QPolygonF, kEstimatorCount>& tracks);
  void dismissBefore();

 signals:
  void beforeDismissed();

 private:
  FloorPlanView* m_view;
  std::array<QCheckBox*, kEstimatorCount> m_tracks{};
  QCheckBox* m_truth;
  QCheckBox* m_footfalls;
  QCheckBox* m_image;
  QToolButton* m_follow;
  QToolButton* m_dismissBefore = nullptr;
  QLabel* m_position;
  ViewState m_state;
};

}  // namespace footnav::ui
