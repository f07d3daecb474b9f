// Table 4 in the window: the residual rate (error over the truth's spread
// along an axis, algorithms.md 11.1) is shown as a dash, with a tooltip
// saying why, where the truth has hardly moved along that axis; elsewhere as
// the number the CLI prints.
#include "nav/io/log_io.hpp"
#include "nav/sim/simulator.hpp"
#include "ui/errors_panel.hpp"
#include "ui/main_window.hpp"
#include "window_test_util.hpp"

#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace footnav;
using namespace footnav::ui;

namespace {
constexpr int kEastResidualRow = 2;  // ui/errors_panel.cpp Row
constexpr int kNorthResidualRow = 5;
}  // namespace

class TstTable4 : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(m_settingsDir.isValid());
    testing::useSettingsIn(m_settingsDir.path());
  }
  void residualRateNeedsATruthThatMoved();

 private:
  QTemporaryDir m_settingsDir;
};

void TstTable4::residualRateNeedsATruthThatMoved() {
  // The corridor: 30 m east and back, so the truth's north spread is a few
  // centimetres of sway.
  QTemporaryDir dir;
  QVERIFY(dir.isValid());
  sim::SimConfig sc;
  sc.route = "corridor";
  sc.seed = 2;
  const sim::SimResult r = sim::simulate(sc);
  const QString walk = dir.filePath(QStringLiteral("walk.csv"));
  io::writeLogFile(walk.toStdString(), r.log);
  io::writeTruthFile(dir.filePath(QStringLiteral("walk_truth.csv")).toStdString(), r.truth);

  const auto w = testing::makeWindow();
  QVERIFY(testing::loadWalk(*w, walk));
  QTableWidget* t = w->errorsPanel()->table();
  for (int col = 0; col < 3; ++col) {
    const QTableWidgetItem* north = t->item(kNorthResidualRow, col);
    const QTableWidgetItem* east = t->item(kEastResidualRow, col);
    QVERIFY(north != nullptr && east != nullptr);
    QCOMPARE(north->text(), QStringLiteral("–"));
    QVERIFY(north->toolTip().contains(QStringLiteral("0.5 m")));
    // East: "residual / confidence", the two adding up to 100.
    const QStringList parts = east->text().split(QStringLiteral(" / "));
    QCOMPARE(parts.size(), 2);
    bool ok1 = false;
    bool ok2 = false;
    const double resid = parts[0].toDouble(&ok1);
    const double conf = parts[1].toDouble(&ok2);
    QVERIFY(ok1 && ok2);
    QVERIFY(resid > 0.0);
    QVERIFY(std::abs(resid + conf - 100.0) < 0.15);
    QVERIFY(east->toolTip().isEmpty());
  }
}

QTEST_MAIN(TstTable4)
#include "tst_table4.moc"
