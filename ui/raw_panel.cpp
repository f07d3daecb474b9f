#include "ui/raw_panel.hpp"

#include "ui/theme.hpp"

#include <QHBoxLayout>
#include <QVBoxLayout>

namespace footnav::ui {

RawPanel::RawPanel(QWidget* parent)
    : Panel(parent), m_denoised(new DerivedSeries(&DerivedSeries::denoise, this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* header = new QHBoxLayout;
  header->addWidget(new QLabel(tr("Live window:")));
  m_window = new QComboBox;
  for (int s : {5, 10, 30, 60}) m_window->addItem(tr("%1 s").arg(s), s);
  m_window->setCurrentIndex(1);
  m_window->setToolTip(tr("How much of the live stream the time plots show"));
  header->addWidget(m_window);
  m_denoiseBox = new QCheckBox(tr("Denoised"));
  m_denoiseBox->setToolTip(
      tr("Overlay the wavelet-denoised accelerometer and gyroscope (the prefilter's settings)"));
  header->addWidget(m_denoiseBox);
  header->addStretch(1);
  m_readout = new QLabel;
  m_readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_readout->setStyleSheet(QStringLiteral("color:#555; font-family:monospace;"));
  // A fixed height and no width of its own: the text changes every frame,
  // and the panel's width must not follow it (narrow docks cut it instead).
  m_readout->ensurePolished();
  m_readout->setFixedHeight(m_readout->sizeHint().height());
  m_readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  m_readout->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  header->addWidget(m_readout, 1);
  layout->addLayout(header);
  connect(m_window, &QComboBox::currentIndexChanged, this,
          [this] { emit windowChanged(windowSeconds()); });
  connect(m_denoiseBox, &QCheckBox::toggled, this, &RawPanel::setDenoisedShown);
  connect(m_denoised, &DerivedSeries::ready, this, [this] {
    m_denoiseBox->setToolTip(m_denoised->error().isEmpty()
                                 ? tr("Wavelet-denoised accelerometer and gyroscope overlaid")
                                 : tr("Not denoised: %1").arg(m_denoised->error()));
    m_key = {};
    refresh(m_state);
  });

  const std::array<QString, 3> titles = {tr("Accelerometer"), tr("Gyroscope"), tr("Magnetometer")};
  const std::array<QString, 3> units = {tr("m/s²"), tr("rad/s"), tr("µT")};
  for (int c = 0; c < 3; ++c) {
    auto* chart = new TimeChart(titles[c], units[c]);
    chart->setLegendVisible(c == 0);
    std::vector<int> lines;
    for (int axis = 0; axis < 3; ++axis) {
      lines.push_back(chart->addLine(QStringLiteral("xyz").mid(axis, 1), theme::axisColor(axis)));
    }
    // x, y and z in one pass over the samples.
    chart->setGroupFiller(lines, sampleGroupFiller<3>(&m_state, [c](const app::SampleRec& s) {
                            const auto& v = c == 0 ? s.acc : (c == 1 ? s.gyr : s.mag);
                            return std::array<double, 3>{v[0], v[1], v[2]};
                          }));
    chart->setMinSpan(c == 0 ? 2.0 : (c == 1 ? 0.5 : 10.0));
    if (c < 2) {
      // The denoised overlay: darker, over the raw lines; hidden until switched on.
      auto& dl = m_denoisedLines[static_cast<std::size_t>(c)];
      for (int axis = 0; axis < 3; ++axis) {
        dl.push_back(chart->addLine(tr("%1 denoised").arg(QStringLiteral("xyz").mid(axis, 1)),
                                    theme::axisColor(axis).darker(160), false, 1.6));
        chart->setLineVisible(dl.back(), false);
      }
      chart->setGroupFiller(
          dl, [this, c](double t0, double t1, int cols, QList<QPointF>* const* outs) {
            const DerivedStore* st = m_denoised->store();
            if (!st) return;
            fillGroup<3>(
                *st, st->size(), t0, t1, cols, [](const DerivedRec& r) { return r.t; },
                [c](const DerivedRec& r) {
                  const auto& v = c == 0 ? r.a : r.b;
                  return std::array<double, 3>{v[0], v[1], v[2]};
                },
                outs);
          });
    }
    if (c == 2) chart->setEmptyText(tr("no magnetometer in this walk"));
    connect(chart, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
    m_charts[static_cast<std::size_t>(c)] = chart;
    layout->addWidget(chart, 1);
  }
  alignTimeCharts({m_charts.begin(), m_charts.end()});  // one time axis under the cursor
}

void RawPanel::setDenoisedShown(bool on) {
  if (m_denoiseBox->isChecked() != on) m_denoiseBox->setChecked(on);
  m_denoised->setEnabled(on);
  for (int c = 0; c < 2; ++c) {
    for (int l : m_denoisedLines[static_cast<std::size_t>(c)])
      m_charts[static_cast<std::size_t>(c)]->setLineVisible(l, on);
  }
  m_key = {};
  refresh(m_state);
}

double RawPanel::windowSeconds() const { return m_window->currentData().toDouble(); }

void RawPanel::refresh(const ViewState& state) {
  m_state = state;
  m_denoised->update(state);
  const RefreshKey key = refreshKey(state, width() + height());
  if (key == m_key) {
    setCursorTime(state.cursor);
    return;
  }
  m_key = key;
  for (TimeChart* c : m_charts) c->refresh(state.t0, state.t1);
  setCursorTime(state.cursor);
}

void RawPanel::setCursorTime(double t) {
  for (TimeChart* c : m_charts) c->setCursorTime(t);
  if (!m_state.walk || m_state.samples == 0) {
    m_readout->clear();
    return;
  }
  const auto& store = m_state.walk->samples;
  std::size_t i = store.lowerBound(m_state.samples, t, sampleTime);
  if (i >= m_state.samples) i = m_state.samples - 1;
  const app::SampleRec& s = store[i];
  m_readout->setText(
      readoutText(s.t, {s.acc[0], s.acc[1], s.acc[2]}, {s.gyr[0], s.gyr[1], s.gyr[2]}));
}

QString RawPanel::readoutText(double t, const std::array<double, 3>& acc,
                              const std::array<double, 3>& gyr) const {
  return tr("t %1 s  a %2 %3 %4  ω %5 %6 %7")
      .arg(theme::fixed(t, 2), theme::fixed(acc[0], 2, 6), theme::fixed(acc[1], 2, 6),
           theme::fixed(acc[2], 2, 6), theme::fixed(gyr[0], 2, 6), theme::fixed(gyr[1], 2, 6),
           theme::fixed(gyr[2], 2, 6));
}

}  // namespace footnav::ui
