#include "ui/attitude_panel.hpp"

#include "ui/theme.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace footnav::ui {

AttitudePanel::AttitudePanel(QWidget* parent) : Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* header = new QHBoxLayout;
  header->addWidget(new QLabel(tr("Attitude of:")));
  m_source = new QComboBox;
  m_source->addItem(tr("Attitude fusion"), -1);
  for (int i = 0; i < static_cast<int>(kEstimatorCount); ++i) {
    m_source->addItem(theme::estimatorLabel(static_cast<std::size_t>(i)), i);
  }
  m_source->setCurrentIndex(3);
  header->addWidget(m_source);
  header->addStretch(1);
  layout->addLayout(header);

  auto* body = new QHBoxLayout;
  m_chart = new TimeChart(tr("Roll, pitch, yaw"), tr("deg"));
  const QStringList names = {tr("roll"), tr("pitch"), tr("yaw")};
  std::vector<int> lines;
  for (int a = 0; a < 3; ++a) lines.push_back(m_chart->addLine(names[a], theme::axisColor(a)));
  m_chart->setGroupFiller(lines, epochGroupFiller<3>(&m_state, [this](const app::EpochRec& e) {
                            const std::array<float, 3>& a = rpy(e);
                            return std::array<double, 3>{a[0], a[1], a[2]};
                          }));
  m_chart->setMinSpan(20.0);
  connect(m_chart, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
  body->addWidget(m_chart, 3);
  m_indicator = new AttitudeIndicator;
  body->addWidget(m_indicator, 2);
  layout->addLayout(body, 1);
  m_sourceIndex = m_source->currentData().toInt();
  connect(m_source, &QComboBox::currentIndexChanged, this, [this] {
    m_sourceIndex = m_source->currentData().toInt();
    m_key = {};
    refresh(m_state);
  });
}

const std::array<float, 3>& AttitudePanel::rpy(const app::EpochRec& e) const {
  const int s = source();
  return s < 0 ? e.fusionRpyDeg : e.est[static_cast<std::size_t>(s)].rpyDeg;
}

void AttitudePanel::refresh(const ViewState& state) {
  m_state = state;
  const RefreshKey key = refreshKey(state, width() + height());
  if (key == m_key) {
    setCursorTime(state.cursor);
    return;
  }
  m_key = key;
  m_chart->refresh(state.t0, state.t1);
  setCursorTime(state.cursor);
}

void AttitudePanel::setCursorTime(double t) {
  m_chart->setCursorTime(t);
  if (!m_state.run || m_state.epochs == 0) {
    m_indicator->setAttitude(0, 0, 0, false);
    return;
  }
  const auto& a = rpy(m_state.run->epochs[m_state.epochAt(t)]);
  m_indicator->setAttitude(a[0], a[1], a[2], true);
}

}  // namespace footnav::ui
