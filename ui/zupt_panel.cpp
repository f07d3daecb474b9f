#include "ui/zupt_panel.hpp"

#include "ui/theme.hpp"

#include <QHBoxLayout>

#include <QPainter>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

namespace footnav::ui {

namespace {
constexpr int kLaneHeight = 13;
struct Lane {
  const char* name;
  app::EpochFlag flag;
};
// Names in the context of LaneStrip (translated when drawn).
constexpr Lane kLanes[] = {
    {"C1 |a|", app::kFlagC1},
    {"C2 σa", app::kFlagC2},
    {"C3 |ω|", app::kFlagC3},
    {QT_TRANSLATE_NOOP("footnav::ui::LaneStrip", "raw"), app::kFlagRaw},
    {QT_TRANSLATE_NOOP("footnav::ui::LaneStrip", "stance"), app::kFlagStance}};
}  // namespace

LaneStrip::LaneStrip(QWidget* parent) : QWidget(parent) {
  setMinimumHeight(5 * kLaneHeight + 4);
  setMaximumHeight(5 * kLaneHeight + 4);
}

void LaneStrip::setData(const ViewState* state, double t0, double t1, double plotLeft,
                        double plotWidth) {
  m_state = state;
  m_t0 = t0;
  m_t1 = t1;
  m_left = plotLeft;
  m_width = plotWidth;
  update();
}

void LaneStrip::setCursorTime(double t) {
  m_cursor = t;
  update();
}

const std::vector<std::uint8_t>& LaneStrip::columnBits(int columns) {
  const bool data = m_state && m_state->run && m_state->epochs > 0 && m_t1 > m_t0;
  const BitsKey key{data ? m_state->epochs : 0, m_t0, m_t1, columns};
  const std::shared_ptr<const app::Run> run = data ? m_state->run : nullptr;
  if (key == m_bitsKey && m_bitsRun.lock() == run &&
      m_bits.size() == static_cast<std::size_t>(columns)) {
    return m_bits;
  }
  m_bitsKey = key;
  m_bitsRun = run;
  m_bits.assign(static_cast<std::size_t>(columns), 0);
  if (data) {
    const auto& ep = m_state->run->epochs;
    const auto [first, last] = visibleRange(ep, m_state->epochs, m_t0, m_t1, epochTime);
    forEachSpan(ep, first, last, [&](const app::EpochRec* e, std::size_t count) {
      for (const app::EpochRec* end = e + count; e != end; ++e) {
        const double x = (e->t - m_t0) / (m_t1 - m_t0) * columns;
        if (x < 0 || x >= columns) continue;
        m_bits[static_cast<std::size_t>(x)] |= static_cast<std::uint8_t>(e->flags & 0x1F);
      }
    });
  }
  return m_bits;
}

void LaneStrip::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().base());
  QFont f = font();
  f.setPointSizeF(f.pointSizeF() - 2);
  p.setFont(f);
  const int columns = std::max(1, static_cast<int>(m_width));
  const std::vector<std::uint8_t>& bits = columnBits(columns);
  for (int l = 0; l < 5; ++l) {
    const double y = 2 + l * kLaneHeight;
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRectF(0, y, m_left - 4, kLaneHeight), Qt::AlignRight | Qt::AlignVCenter,
               tr(kLanes[l].name));
    p.fillRect(QRectF(m_left, y + 1, m_width, kLaneHeight - 2), QColor(0xF3, 0xF4, 0xF6));
    const QColor on = l == 4 ? theme::estimatorColor(2) : QColor(0x5A, 0x6B, 0x7D);
    int run0 = -1;
    for (int c = 0; c <= columns; ++c) {
      const bool set = c < columns && (bits[static_cast<std::size_t>(c)] & kLanes[l].flag) != 0;
      if (set && run0 < 0) run0 = c;
      if (!set && run0 >= 0) {
        p.fillRect(QRectF(m_left + run0, y + 2, c - run0, kLaneHeight - 4), on);
        run0 = -1;
      }
    }
  }
  if (m_cursor >= m_t0 && m_cursor <= m_t1 && m_t1 > m_t0) {
    const double x = m_left + (m_cursor - m_t0) / (m_t1 - m_t0) * m_width;
    p.setPen(QPen(theme::cursorColor(), 1.2));
    p.drawLine(QPointF(x, 0), QPointF(x, height()));
  }
}

ZuptPanel::ZuptPanel(QWidget* parent) : Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  auto* header = new QHBoxLayout;
  m_fraction = new QLabel(tr("Stance: –"));
  header->addWidget(m_fraction);
  header->addStretch(1);
  m_warning =
      new QLabel(tr("⚠ Almost no stance detected: is the module on the foot? "
                    "Are the thresholds right?"));
  m_warning->setStyleSheet(QStringLiteral(
      "QLabel{background:#FFF3CD;color:#7A5A00;border:1px solid #E0C060;border-radius:3px;"
      "padding:1px 6px;}"));
  m_warning->hide();
  header->addWidget(m_warning);
  layout->addLayout(header);

  m_acc = new TimeChart(tr("|a| specific force"), tr("m/s²"));
  const int acc = m_acc->addLine(tr("|a|"), theme::axisColor(2));
  m_acc->setFiller(
      acc, epochFiller(&m_state, [](const app::EpochRec& e) -> double { return e.accNorm; }));
  m_acc->setBands([this](double t0, double t1, std::vector<TimeChart::Band>& out) {
    stanceBands(m_state, t0, t1, out);
  });
  m_acc->setMinSpan(4.0);
  m_acc->setLegendVisible(false);

  m_gyro = new TimeChart(tr("|ω| and variance of |a|"), tr("rad/s"));
  const int gyro = m_gyro->addLine(tr("|ω|"), theme::axisColor(0));
  m_gyro->setSecondaryAxis(tr("(m/s²)²"));
  const int var = m_gyro->addLine(tr("σ²|a|"), QColor(0x8E, 0x44, 0xAD), true);
  // The adapted threshold: T_ω times the detector's tau (1 = the fixed one).
  const int adapted = m_gyro->addLine(tr("adapted T ω"), theme::thresholdColor());
  m_gyro->setGroupFiller(
      {gyro, var, adapted}, epochGroupFiller<3>(&m_state, [this](const app::EpochRec& e) {
        const double tw = m_state.run ? m_state.run->config().detector.gyroMax : 0.0;
        return std::array<double, 3>{e.gyroNorm, e.accVar, tw * e.detThreshold};
      }));
  m_gyro->setBands([this](double t0, double t1, std::vector<TimeChart::Band>& out) {
    stanceBands(m_state, t0, t1, out);
  });
  m_gyro->setMinSpan(1.0);
  m_gyro->setMinSpan(1.0, true);
  // Tab 1: the detector; tab 2: the velocity its stances correct.
  m_tabs = new QTabWidget;
  m_tabs->setDocumentMode(true);
  auto* detector = new QWidget;
  auto* dl = new QVBoxLayout(detector);
  dl->setContentsMargins(0, 0, 0, 0);
  dl->setSpacing(2);
  for (TimeChart* c : {m_acc, m_gyro}) {
    connect(c, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
    dl->addWidget(c, 1);
  }
  alignTimeCharts({m_acc, m_gyro});  // one time axis under the cursor (and the lanes)
  m_lanes = new LaneStrip;
  dl->addWidget(m_lanes);
  m_tabs->addTab(detector, tr("Detector"));

  auto* velocity = new QWidget;
  auto* vl = new QVBoxLayout(velocity);
  vl->setContentsMargins(0, 0, 0, 0);
  vl->setSpacing(2);
  auto* vh = new QHBoxLayout;
  vh->addWidget(new QLabel(tr("Velocity of:")));
  m_velocitySource = new QComboBox;
  for (std::size_t i = 0; i < kEstimatorCount; ++i)
    m_velocitySource->addItem(theme::estimatorLabel(i), static_cast<int>(i));
  m_velocitySource->setCurrentIndex(2);
  vh->addWidget(m_velocitySource);
  vh->addStretch(1);
  vl->addLayout(vh);
  m_velocity = new TimeChart(tr("Velocity (ZUPT-corrected), stance shaded"), tr("m/s"));
  std::vector<int> vlines;
  const QStringList names = {tr("east"), tr("north"), tr("up")};
  for (int a = 0; a < 3; ++a) vlines.push_back(m_velocity->addLine(names[a], theme::axisColor(a)));
  vlines.push_back(m_velocity->addLine(tr("ground speed"), theme::truthColor(), false, 1.8));
  m_velocity->setGroupFiller(vlines, epochGroupFiller<4>(&m_state, [this](const app::EpochRec& e) {
                               const auto& v = e.est[m_velocityEst].vMm;
                               return std::array<double, 4>{v[0] * 1e-3, v[1] * 1e-3, v[2] * 1e-3,
                                                            std::hypot(v[0], v[1]) * 1e-3};
                             }));
  m_velocity->setBands([this](double t0, double t1, std::vector<TimeChart::Band>& out) {
    stanceBands(m_state, t0, t1, out);
  });
  m_velocity->setMinSpan(0.5);
  connect(m_velocity, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
  vl->addWidget(m_velocity, 1);
  m_tabs->addTab(velocity, tr("Velocity"));
  layout->addWidget(m_tabs, 1);
  connect(m_velocitySource, &QComboBox::currentIndexChanged, this,
          [this] { showVelocity(m_velocitySource->currentData().toInt()); });
  connect(m_tabs, &QTabWidget::currentChanged, this, [this] {
    m_key = {};

    refresh(m_state);
  });
}

void ZuptPanel::showVelocity(int estimator) {
  m_velocityEst = static_cast<std::size_t>(std::clamp(estimator, 0, 2));
  if (m_velocitySource->currentIndex() != estimator) m_velocitySource->setCurrentIndex(estimator);
  m_tabs->setCurrentIndex(1);
  m_key = {};
  refresh(m_state);
}

void ZuptPanel::updateThresholds() {
  if (!m_state.run || m_state.run.get() == m_thresholdRun) return;
  m_thresholdRun = m_state.run.get();
  const DetectorConfig& d = m_state.run->config().detector;
  const QColor c = theme::thresholdColor();
  m_acc->setHLines({{d.accMin, c, tr("T a,min %1").arg(d.accMin), false},
                    {d.accMax, c, tr("T a,max %1").arg(d.accMax), false}});
  m_gyro->setHLines(
      {{d.gyroMax, c, tr("T ω %1").arg(d.gyroMax), false},
       {d.accVarMax, QColor(0x8E, 0x44, 0xAD), tr("T σa %1").arg(d.accVarMax), true}});
}

void ZuptPanel::refresh(const ViewState& state) {
  m_state = state;
  updateThresholds();
  const RefreshKey key = refreshKey(state, width() + height());
  if (key == m_key) {
    setCursorTime(state.cursor);
    return;
  }
  m_key = key;
  if (m_tabs->currentIndex() == 1) {
    // Only the visible tab is drawn.
    m_velocity->refresh(state.t0, state.t1);
    setCursorTime(state.cursor);
    return;
  }
  m_acc->refresh(state.t0, state.t1);
  m_gyro->refresh(state.t0, state.t1);
  const QRectF plot = m_acc->chart()->plotArea();
  const QPoint origin = m_acc->mapTo(this, QPoint(0, 0)) - m_lanes->mapTo(this, QPoint(0, 0));
  m_lanes->setData(&m_state, state.t0, state.t1, plot.left() + origin.x(), plot.width());
  setCursorTime(state.cursor);
}

void ZuptPanel::setCursorTime(double t) {
  m_velocity->setCursorTime(t);
  m_acc->setCursorTime(t);
  m_gyro->setCursorTime(t);
  m_lanes->setCursorTime(t);
}

void ZuptPanel::setStance(double fraction, bool warning) {
  m_fraction->setText(tr("Stance: %1 %").arg(100.0 * fraction, 0, 'f', 1));
  m_warning->setVisible(warning);
}

}  // namespace footnav::ui
