// Floor-plan calibration (issue 6, "Floor plans"): a click sequence of two
// points 200 px apart typed as 5 m gives 0.025 m/px; origin and rotation map
// pixels to local metres and back; the calibration round-trips through its
// JSON file beside the plan; checkpoints are edited, saved as log-format.md
// section 3 and measured against a track.
#include "ui/plan_calibration.hpp"

#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QImage>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace footnav;
using footnav::ui::CheckpointEditor;
using footnav::ui::PlanCalibration;
using footnav::ui::PlanCalibrationDialog;
using footnav::ui::ScaleClicks;

namespace {

bool near(const QPointF& a, const QPointF& b, double tol = 1e-9) {
  return std::abs(a.x() - b.x()) < tol && std::abs(a.y() - b.y()) < tol;
}

QString str(const QPointF& p) { return QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y()); }

}  // namespace

class TestPlanCalibration : public QObject {
  Q_OBJECT

 private slots:
  void clickSequenceGivesScale() {
    QImage plan(400, 300, QImage::Format_RGB32);
    plan.fill(Qt::white);
    PlanCalibrationDialog dlg(plan);
    dlg.picture()->setFixedSize(400, 300);  // 1 image px per widget px
    dlg.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dlg));
    QSignalSpy spy(&dlg, &PlanCalibrationDialog::calibrated);
    auto* apply = dlg.findChild<QPushButton*>("applyScale");
    QVERIFY(!apply->isEnabled());
    QTest::mouseClick(dlg.picture(), Qt::LeftButton, {}, dlg.widgetPoint({100, 150}));
    QCOMPARE(dlg.clicks().count(), 1);
    QTest::mouseClick(dlg.picture(), Qt::LeftButton, {}, dlg.widgetPoint({300, 150}));
    QVERIFY(dlg.clicks().ready());
    QCOMPARE(dlg.clicks().pixels(), 200.0);
    QVERIFY(apply->isEnabled());
    dlg.findChild<QDoubleSpinBox*>("distance")->setValue(5.0);
    apply->click();
    QCOMPARE(spy.count(), 1);
    QCOMPARE(dlg.calibration().metresPerPixel, 0.025);
    // Right click puts the origin; rotation typed.
    QTest::mouseClick(dlg.picture(), Qt::RightButton, {}, dlg.widgetPoint({100, 150}));
    QVERIFY(near(dlg.calibration().originPx, {100, 150}));
    dlg.findChild<QDoubleSpinBox*>("rotation")->setValue(90.0);
    QCOMPARE(dlg.calibration().rotationDeg, 90.0);
    // Pixel 40 px right of the origin = 1 m; with 90 deg that is local +y.
    QVERIFY2(near(dlg.calibration().toLocal({140, 150}), {0.0, 1.0}),
             qPrintable(str(dlg.calibration().toLocal({140, 150}))));
    QCOMPARE(dlg.findChild<QDoubleSpinBox*>("originX")->value(), 100.0);
    QCOMPARE(dlg.findChild<QDoubleSpinBox*>("originY")->value(), 150.0);
    dlg.findChild<QDoubleSpinBox*>("originX")->setValue(60.0);  // typed origin
    QVERIFY(near(dlg.calibration().originPx, {60, 150}));
    QVERIFY(!dlg.calibration().anchor);
    dlg.findChild<QGroupBox*>("anchor")->setChecked(true);
    dlg.findChild<QDoubleSpinBox*>("latitude")->setValue(47.376887);
    dlg.findChild<QDoubleSpinBox*>("longitude")->setValue(8.541694);
    dlg.findChild<QDoubleSpinBox*>("heading")->setValue(15.0);
    QVERIFY(dlg.calibration().anchor);
    QCOMPARE(dlg.calibration().anchor->latitudeDeg, 47.376887);
    QCOMPARE(dlg.calibration().anchor->headingDeg, 15.0);
    dlg.findChild<QGroupBox*>("anchor")->setChecked(false);
    QVERIFY(!dlg.calibration().anchor);
    // A third click starts a new pair.
    QTest::mouseClick(dlg.picture(), Qt::LeftButton, {}, dlg.widgetPoint({10, 10}));
    QCOMPARE(dlg.clicks().count(), 1);
  }

  void scaleClicksModel() {
    ScaleClicks c;
    QVERIFY(!c.metresPerPixel(5.0));
    c.click({50, 50});
    c.click({50, 250});
    QCOMPARE(*c.metresPerPixel(5.0), 0.025);
    QVERIFY(!c.metresPerPixel(0.0));
    c.click({0, 0});
    c.click({0, 0});  // the same point twice: no scale
    QVERIFY(!c.metresPerPixel(5.0));
    PlanCalibration cal;
    QVERIFY(!cal.setScaleFromClicks({1, 1}, {1, 1}, 5.0));
    QVERIFY(!cal.isCalibrated());
    QVERIFY(cal.setScaleFromClicks({0, 0}, {120, 160}, 5.0));  // 200 px
    QCOMPARE(cal.metresPerPixel, 0.025);
  }

  void originAndRotationMapPoints() {
    PlanCalibration cal;
    cal.metresPerPixel = 0.025;
    cal.originPx = {100, 200};
    // Rotation 0: image right = east, image up = north.
    QVERIFY(near(cal.toLocal({100, 200}), {0, 0}));
    QVERIFY(near(cal.toLocal({140, 200}), {1, 0}));
    QVERIFY(near(cal.toLocal({100, 160}), {0, 1}));
    QVERIFY(near(cal.toLocal({300, 400}), {5, -5}));
    // Rotation 90: image right = north, image up = west.
    cal.rotationDeg = 90.0;
    QVERIFY(near(cal.toLocal({140, 200}), {0, 1}));
    QVERIFY(near(cal.toLocal({100, 160}), {-1, 0}));
    // Rotation 30 deg: a point 2 m along the image's x axis.
    cal.rotationDeg = 30.0;
    const QPointF p = cal.toLocal({180, 200});
    QVERIFY(near(p, {2.0 * std::cos(kPi / 6), 2.0 * std::sin(kPi / 6)}));
    // And back.
    for (const QPointF& m : {QPointF(0, 0), QPointF(3.5, -1.25), QPointF(-10, 20)}) {
      QVERIFY2(near(cal.toLocal(cal.toImage(m)), m), qPrintable(str(m)));
    }
    QVERIFY(near(cal.toImage({0, 0}), {100, 200}));
  }

  void jsonRoundTripBesideThePlan() {
    QTemporaryDir dir;
    const QString planPath = dir.filePath(QStringLiteral("plan.png"));
    QCOMPARE(PlanCalibration::sidecarPath(planPath), planPath + QStringLiteral(".footnav.json"));
    QString error;
    QVERIFY(!PlanCalibration::load(planPath, &error));  // none yet: not an error
    QVERIFY(error.isEmpty());
    PlanCalibration cal;
    cal.metresPerPixel = 0.025;
    cal.originPx = {123.5, 456.25};
    cal.rotationDeg = -12.5;
    cal.imageSize = {800, 600};
    cal.anchor = app::GeoAnchor{47.376887, 8.541694, 15.0, 408.0};
    QVERIFY2(cal.save(planPath, &error), qPrintable(error));
    const auto back = PlanCalibration::load(planPath, &error);
    QVERIFY2(back, qPrintable(error));
    QCOMPARE(back->toJson(), cal.toJson());
    QCOMPARE(back->metresPerPixel, 0.025);
    QVERIFY(near(back->originPx, cal.originPx));
    QCOMPARE(back->rotationDeg, -12.5);
    QCOMPARE(back->imageSize, QSize(800, 600));
    QVERIFY(back->anchor);
    QCOMPARE(back->anchor->headingDeg, 15.0);
    QVERIFY(near(back->toLocal({500, 100}), cal.toLocal({500, 100})));
    // Without an anchor the key is absent and comes back absent.
    cal.anchor.reset();
    QVERIFY(!PlanCalibration::fromJson(cal.toJson(), &error)->anchor);
  }

  void badCalibrationFilesAreNamed() {
    QTemporaryDir dir;
    const QString planPath = dir.filePath(QStringLiteral("plan.png"));
    QFile f(PlanCalibration::sidecarPath(planPath));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "footnav-plan-calibration/1", "metres_per_pixel": 0.02,
               "origin_px": [0, 0], "rotation": 3})");
    f.close();
    QString error;
    QVERIFY(!PlanCalibration::load(planPath, &error));
    QVERIFY2(error.contains(QStringLiteral("'rotation'")), qPrintable(error));
    QVERIFY(error.contains(QStringLiteral("plan.png.footnav.json")));
    QJsonObject o = PlanCalibration{}.toJson();
    o["origin_px"] = QJsonArray{1};
    QVERIFY(!PlanCalibration::fromJson(o, &error));
    QVERIFY(error.contains(QStringLiteral("origin_px")));
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write("{not json");
    f.close();
    QVERIFY(!PlanCalibration::load(planPath, &error));
    QVERIFY(!error.isEmpty());
  }

  void checkpointEditing() {
    CheckpointEditor ed;
    QCOMPARE(ed.add({0.0, 2.5}, QStringLiteral("start")), std::size_t{0});
    ed.add({-2.9, 3.5});
    ed.add({1.04, 5.55});
    ed.add({0.1, 2.6}, QStringLiteral("end"));
    QVERIFY(ed.isModified());
    QCOMPARE(ed.hit({-2.8, 3.4}, 0.3), 1);
    QCOMPARE(ed.hit({10, 10}, 0.3), -1);
    QVERIFY(ed.move(1, {-3.0, 3.0}));
    QVERIFY(ed.remove(2));
    QVERIFY(!ed.remove(7));
    QVERIFY(ed.setLabel(1, QStringLiteral("door, east")));
    QCOMPARE(ed.insert(1, {5.0, 5.0}, QStringLiteral("mid")), std::size_t{1});
    QCOMPARE(ed.checkpoints().size(), std::size_t{4});

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("checkpoints.csv"));
    QString error;
    QVERIFY2(ed.save(path, &error), qPrintable(error));
    QVERIFY(!ed.isModified());
    const auto back = io::readCheckpoints(path.toStdString());
    QCOMPARE(back.size(), std::size_t{4});
    QCOMPARE(back[0].label, std::string("start"));
    QCOMPARE(back[1].label, std::string("mid"));
    QCOMPARE(back[2].x, -3.0);
    QCOMPARE(back[2].label, std::string("door  east"));
    CheckpointEditor other;
    QVERIFY2(other.load(path, &error), qPrintable(error));
    QCOMPARE(other.checkpoints().size(), std::size_t{4});
    QVERIFY(!other.load(dir.filePath(QStringLiteral("none.csv")), &error));
    QVERIFY(error.contains(QStringLiteral("none.csv")));
  }

  void distanceToTrack() {
    CheckpointEditor ed;
    ed.add({0, 0});
    ed.add({5, 1});
    ed.add({10, -2});
    std::vector<eval::TrackPoint> track;
    for (int i = 0; i <= 100; ++i) track.push_back({i * 0.1, Vec3(0.1 * i, 0.0, 0.0)});
    const auto d = ed.distancesToTrack(track);
    QCOMPARE(d.size(), std::size_t{3});
    QVERIFY(std::abs(d[0]) < 1e-9);
    QVERIFY(std::abs(d[1] - 1.0) < 1e-9);
    QVERIFY(std::abs(d[2] - 2.0) < 1e-9);
    const auto none = ed.distancesToTrack({});
    QVERIFY(std::isnan(none[0]));
  }
};

QTEST_MAIN(TestPlanCalibration)
#include "tst_plan_calibration.moc"
