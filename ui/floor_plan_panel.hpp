// Dock 4, floor plan: the canvas and its toggles (each track, truth,
// footfalls, plan image, follow, fit). A language change re-sets every text
// of its toolbar in place (retranslateUi), keeping the toggles and the view.
#pragma once

#include "ui/floor_plan_view.hpp"
#include "ui/panel.hpp"

#include <QCheckBox>
#include <QLabel>
#include <QSpinBox>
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

  // ----- The map estimator (issue 14): its toggle, the walls and their
  // threshold, "Set start", and the confidence readout.
  [[nodiscard]] QCheckBox* mapToggle() const { return m_mapBox; }
  [[nodiscard]] QCheckBox* wallsToggle() const { return m_walls; }
  [[nodiscard]] QSpinBox* wallThreshold() const { return m_threshold; }
  [[nodiscard]] QToolButton* setStartButton() const { return m_setStart; }
  [[nodiscard]] QLabel* mapReadout() const { return m_mapReadout; }
  /// Shows `threshold` without emitting wallThresholdChanged.
  void setWallThreshold(int threshold);

 signals:
  void beforeDismissed();
  /// The user changed the wall threshold (grey level below which a pixel is a wall).
  void wallThresholdChanged(int threshold);

 protected:
  /// QEvent::LanguageChange (installTranslations): retranslateUi().
  void changeEvent(QEvent* event) override;

 private:
  /// Every text and tooltip of the two toolbar rows in the installed
  /// language, the readouts derived again; the constructor calls it too.
  void retranslateUi();
  void updatePosition();
  FloorPlanView* m_view;
  std::array<QCheckBox*, kEstimatorCount> m_tracks{};
  QCheckBox* m_truth;
  QCheckBox* m_footfalls;
  QCheckBox* m_image;
  QToolButton* m_follow;
  QToolButton* m_fit;
  QToolButton* m_dismissBefore = nullptr;
  QLabel* m_position;
  QCheckBox* m_mapBox = nullptr;
  QCheckBox* m_walls = nullptr;
  QSpinBox* m_threshold = nullptr;
  QToolButton* m_setStart = nullptr;
  QLabel* m_mapReadout = nullptr;
  void updateMapReadout();
  ViewState m_state;
  double m_cursor = 0.0;
};

}  // namespace footnav::ui
