#include "ui/attitude_panel.hpp"

#include "ui/theme.hpp"

#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace footnav::ui {

AttitudePanel::AttitudePanel(QWidget* parent)
    : Panel(parent), m_raw(new DerivedSeries(&DerivedSeries::rawAttitude, this)) {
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
  m_rawBox = new QCheckBox(tr("Raw measurement"));
  m_rawBox->setToolTip(
      tr("Overlay the raw attitude: roll and pitch from the accelerometer, "
         "yaw from the tilt-compensated magnetometer"));
  header->addWidget(m_rawBox);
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
  for (int a = 0; a < 3; ++a) {
    QColor c = theme::axisColor(a);
    c.setAlpha(120);
    m_rawLines.push_back(m_chart->addLine(tr("raw %1").arg(names[a]), c, false, 1.0));
    m_chart->setLineVisible(m_rawLines.back(), false);
  }
  m_chart->setGroupFiller(
      m_rawLines, [this](double t0, double t1, int cols, QList<QPointF>* const* outs) {
        const DerivedStore* st = m_raw->store();
        if (!st) return;
        fillGroup<3>(
            *st, st->size(), t0, t1, cols, [](const DerivedRec& r) { return r.t; },
            [](const DerivedRec& r) {
              return std::array<double, 3>{r.a[0], r.a[1], r.a[2]};
            },
            outs);
      });
  m_chart->setMinSpan(20.0);
  connect(m_chart, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
  body->addWidget(m_chart, 3);
  m_indicator = new AttitudeIndicator;
  body->addWidget(m_indicator, 2);
  layout->addLayout(body, 1);
  m_sourceIndex = m_source->currentData().toInt();
  connect(m_rawBox, &QCheckBox::toggled, this, &AttitudePanel::setRawShown);
  connect(m_raw, &DerivedSeries::ready, this, [this] {
    m_key = {};
    refresh(m_state);
  });
  connect(m_source, &QComboBox::currentIndexChanged, this, [this] {
    m_sourceIndex = m_source->currentData().toInt();
    connect(m_rawBox, &QCheckBox::toggled, this, &AttitudePanel::setRawShown);
    connect(m_raw, &DerivedSeries::ready, this, [this] {
      m_key = {};
      refresh(m_state);
    });
    m_key = {};
    refresh(m_state);
  });
}

void AttitudePanel::setRawShown(bool on) {
  if (m_rawBox->isChecked() != on) m_rawBox->setChecked(on);
  m_raw->setEnabled(on);
  for (int l : m_rawLines) m_chart->setLineVisible(l, on);
  m_key = {};
  refresh(m_state);
}

const std::array<float, 3>& AttitudePanel::rpy(const app::EpochRec& e) const {
  const int s = source();
  return s < 0 ? e.fusionRpyDeg : e.est[static_cast<std::size_t>(s)].rpyDeg;
}

void AttitudePanel::refresh(const ViewState& state) {
  m_state = state;
  m_raw->update(state);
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
