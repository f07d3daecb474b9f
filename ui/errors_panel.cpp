#include "ui/errors_panel.hpp"

#include "ui/theme.hpp"

#include <QDateTime>
#include <QHeaderView>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>

namespace footnav::ui {

namespace {
/// m: below this RMS spread of the truth along an axis, no residual rate is shown.
constexpr double kMinSpreadM = 0.5;

enum Row {
  kEastRange,
  kEastRmse,
  kEastResidual,
  kNorthRange,
  kNorthRmse,
  kNorthResidual,
  kRmse2d,
  kCep50,
  kCep95,
  kFinal,
  kDistance,
  kRowCount
};
}  // namespace

ErrorsPanel::ErrorsPanel(QWidget* parent) : Panel(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->setSpacing(2);
  m_reference = new QLabel;
  m_reference->setStyleSheet(QStringLiteral("color:#555;"));
  layout->addWidget(m_reference);

  auto* split = new QSplitter(Qt::Horizontal);
  auto* plots = new QWidget;
  auto* plotLayout = new QVBoxLayout(plots);
  plotLayout->setContentsMargins(0, 0, 0, 0);
  plotLayout->setSpacing(0);
  m_east = new TimeChart(tr("East error"), tr("m"));
  m_north = new TimeChart(tr("North error"), tr("m"));
  for (int axis = 0; axis < 2; ++axis) {
    TimeChart* c = axis == 0 ? m_east : m_north;
    std::vector<int> lines;
    for (std::size_t e = 0; e < kEstimatorCount; ++e) {
      lines.push_back(c->addLine(theme::estimatorLabel(e), theme::estimatorColor(e), false,
                                 e == 2 ? 1.8 : 1.3));
    }
    const auto a = static_cast<std::size_t>(axis);
    c->setGroupFiller(
        lines, errorGroupFiller<kEstimatorCount>(&m_state, [a](const app::ErrorRec& r) {
          return std::array<double, kEstimatorCount>{r.en[0][a], r.en[1][a], r.en[2][a]};
        }));
    c->setMinSpan(0.2);
    c->setLegendVisible(axis == 0);
    c->setEmptyText(tr("no truth: errors over time need a timed reference"));
    connect(c, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
    plotLayout->addWidget(c, 1);
  }
  // The axes' meaning goes in the title: a vertical axis title longer than
  // the short plot is tall was cut to "weig..." and "sqrt(R) (...".
  m_internals = new TimeChart(
      tr("OEKF internals: weights f and fading μ (left), √R in mm/s (right)"), QString());
  m_internals->setSecondaryAxis(QString());
  const QStringList w = {tr("f x"), tr("f y"), tr("f z")};
  std::vector<int> lines;
  for (int i = 0; i < 3; ++i)
    lines.push_back(m_internals->addLine(w[i], theme::axisColor(i), false, 1.1));
  lines.push_back(m_internals->addLine(tr("μ fading"), QColor(0x11, 0x11, 0x11), false, 1.4));
  lines.push_back(m_internals->addLine(tr("√R x"), QColor(0x8E, 0x44, 0xAD), true, 1.2));
  // f x, f y, f z, μ and √R in one pass, at the epochs where the OEKF updated
  // or coasted through a slide (the weights 0 there: the measurement unused).
  m_internals->setGroupFiller(lines, epochGroupFiller<5>(&m_state, [](const app::EpochRec& e) {
                                if (!e.has(app::kFlagOekfUpdated) && !e.has(app::kFlagOekfSliding))
                                  return std::array<double, 5>{NAN, NAN, NAN, NAN, NAN};
                                return std::array<double, 5>{
                                    e.oekfWeights[0], e.oekfWeights[1], e.oekfWeights[2],
                                    e.oekfFading,
                                    1000.0 * std::sqrt(std::max(0.0f, e.oekfRDiag[0]))};
                              }));
  m_internals->setMinSpan(1.0);
  m_internals->setMinSpan(5.0, true);
  m_internals->setEmptyText(tr("no OEKF updates yet"));
  connect(m_internals, &TimeChart::cursorRequested, this, &Panel::cursorRequested);
  plotLayout->addWidget(m_internals, 1);
  alignTimeCharts({m_east, m_north, m_internals});  // one time axis under the cursor
  split->addWidget(plots);

  m_table = new QTableWidget(kRowCount, static_cast<int>(kEstimatorCount));
  QStringList cols;
  for (std::size_t e = 0; e < kEstimatorCount; ++e) cols << theme::estimatorLabel(e);
  m_table->setHorizontalHeaderLabels(cols);
  m_table->setVerticalHeaderLabels(
      {tr("E min, max (m)"), tr("E RMSE (m)"), tr("E resid. / conf. (%)"), tr("N min, max (m)"),
       tr("N RMSE (m)"), tr("N resid. / conf. (%)"), tr("2-D RMSE (m)"), tr("CEP50 (m)"),
       tr("CEP95 (m)"), tr("Final (m, % dist.)"), tr("Distance (m)")});
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // Cells on one line ("[-0.016, 0.009]" wrapped at the comma): columns as
  // wide as their text, the table scrolls sideways when the dock is narrower.
  m_table->setWordWrap(false);
  m_table->setTextElideMode(Qt::ElideNone);
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_table->setAlternatingRowColors(true);
  m_table->setToolTip(tr("Table 4 of the seed paper, recomputed (docs/algorithms.md 11.1, 11.2)"));
  QFont f = m_table->font();
  f.setPointSizeF(f.pointSizeF() - 1);
  m_table->setFont(f);
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    auto* h = m_table->horizontalHeaderItem(static_cast<int>(e));
    h->setForeground(theme::estimatorColor(e).darker(120));
    QFont hf = f;
    hf.setBold(true);
    h->setFont(hf);
  }
  split->addWidget(m_table);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setSizes({520, 380});
  layout->addWidget(split, 1);
}

void ErrorsPanel::refresh(const ViewState& state) {
  m_state = state;
  updateTable();
  const RefreshKey key = refreshKey(state, width() + height());
  if (key == m_key) {
    setCursorTime(state.cursor);
    return;
  }
  m_key = key;
  for (TimeChart* c : {m_east, m_north, m_internals}) c->refresh(state.t0, state.t1);
  setCursorTime(state.cursor);
}

void ErrorsPanel::setCursorTime(double t) {
  for (TimeChart* c : {m_east, m_north, m_internals}) c->setCursorTime(t);
}

void ErrorsPanel::updateTable() {
  const qint64 now = QDateTime::currentMSecsSinceEpoch();
  const bool complete = m_state.run && m_state.run->complete.load();
  const bool changedRun = m_state.run.get() != m_tableRun;
  if (!changedRun && (complete == m_tableComplete) && now - m_lastTableMs < 1000) return;
  m_lastTableMs = now;
  m_tableRun = m_state.run.get();
  m_tableComplete = complete;
  const app::RunSummary s = m_state.run ? m_state.run->summary() : app::RunSummary{};
  QString ref;
  if (s.reference == QLatin1String("truth")) {
    ref = tr("Reference: truth (errors = track − truth at the same time)");
  } else if (s.reference == QLatin1String("checkpoints")) {
    ref = tr("Reference: checkpoints (final error and distance to each checkpoint)");
  } else {
    ref = tr("No reference loaded: only the distance walked is known");
  }
  if (!s.aligned.isEmpty()) ref += tr("; tracks rotated so their first metre matches the truth");
  m_reference->setText(ref);
  auto cell = [this](int row, std::size_t col, const QString& text, const QString& tip = {}) {
    auto* item = m_table->item(row, static_cast<int>(col));
    if (!item) {
      item = new QTableWidgetItem;
      item->setTextAlignment(Qt::AlignCenter);
      m_table->setItem(row, static_cast<int>(col), item);
    }
    if (item->text() != text) item->setText(text);  // each refresh: repaint only what changed
    if (item->toolTip() != tip) item->setToolTip(tip);
  };
  const QString dash = QStringLiteral("–");
  for (std::size_t e = 0; e < kEstimatorCount; ++e) {
    const app::EstimatorMetrics& m = s.est[e];
    const bool truth = m.valid && s.reference == QLatin1String("truth");
    auto range = [](const app::AxisMetrics& a) {
      return QStringLiteral("[%1, %2]").arg(theme::fixed(a.minM, 3), theme::fixed(a.maxM, 3));
    };
    // The residual rate is the error against the truth's own spread along
    // the axis (algorithms.md 11.1): early in a walk, or on a walk along
    // one axis, that spread is near zero and the rate means nothing.
    // (nav/eval reports 0 % where the spread is exactly zero.)
    auto flat = [](const app::AxisMetrics& a) {
      if (a.residualPct <= 0.0) return a.rmseM > 0.0;
      return a.rmseM * 100.0 / a.residualPct < kMinSpreadM;
    };
    auto resid = [&](const app::AxisMetrics& a) {
      if (flat(a)) return dash;
      return QStringLiteral("%1 / %2")
          .arg(a.residualPct, 0, 'f', 1)
          .arg(a.confidencePct, 0, 'f', 1);
    };
    const QString flatTip =
        tr("The truth has moved less than %1 m along this axis so far: the residual rate "
           "(error over the truth's spread) is not meaningful yet.")
            .arg(kMinSpreadM, 0, 'f', 1);
    cell(kEastRange, e, truth ? range(m.east) : dash);
    cell(kEastRmse, e, truth ? theme::fixed(m.east.rmseM, 3) : dash);
    cell(kEastResidual, e, truth ? resid(m.east) : dash,
         truth && flat(m.east) ? flatTip : QString());
    cell(kNorthRange, e, truth ? range(m.north) : dash);
    cell(kNorthRmse, e, truth ? theme::fixed(m.north.rmseM, 3) : dash);
    cell(kNorthResidual, e, truth ? resid(m.north) : dash,
         truth && flat(m.north) ? flatTip : QString());
    cell(kRmse2d, e, truth ? theme::fixed(m.rmse2dM, 3) : dash);
    cell(kCep50, e, truth ? theme::fixed(m.cep50M, 3) : dash);
    cell(kCep95, e, truth ? theme::fixed(m.cep95M, 3) : dash);
    cell(kFinal, e,
         m.valid ? QStringLiteral("%1 (%2 %)")
                       .arg(theme::fixed(m.finalM, 3), theme::fixed(m.finalPctDistance, 1))
                 : dash);
    cell(kDistance, e, QString::number(m.distanceM, 'f', 2));
  }
}

}  // namespace footnav::ui
