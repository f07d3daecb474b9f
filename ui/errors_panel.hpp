// Dock 5, errors: east and north error of INS, KF and OEKF against the truth
// over time (the seed paper's Figures 16 and 17), the Table 4 summary beside
// them (algorithms.md 11.1, 11.2), and the OEKF's internals over time:
// outlier weights (6.3), fading factor (7.2) and R (5.2).
#pragma once

#include "ui/panel.hpp"

#include <QLabel>
#include <QTableWidget>

namespace footnav::ui {

class ErrorsPanel : public Panel {
  Q_OBJECT
 public:
  explicit ErrorsPanel(QWidget* parent = nullptr);
  void refresh(const ViewState& state) override;
  void setCursorTime(double t) override;
  [[nodiscard]] QTableWidget* table() const { return m_table; }
  [[nodiscard]] TimeChart* eastChart() const { return m_east; }
  [[nodiscard]] TimeChart* internalsChart() const { return m_internals; }

 private:
  void updateTable();

  ViewState m_state;
  RefreshKey m_key;
  TimeChart* m_east;
  TimeChart* m_north;
  TimeChart* m_internals;
  QTableWidget* m_table;
  QLabel* m_reference;
  qint64 m_lastTableMs = -1000000;
  const void* m_tableRun = nullptr;
  bool m_tableComplete = false;
};

}  // namespace footnav::ui
