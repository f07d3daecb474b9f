// The settings dialog (issue 6, "Tuning"): a threshold typed in comes back in
// config(); reset restores nav/config.hpp's defaults; a saved profile loads
// back identical; a profile with an unknown key is refused naming the key;
// every parameter of PipelineConfig has an editor with a unit and a default.
#include "ui/settings_dialog.hpp"

#include "nav/config_json.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

using namespace footnav;
using footnav::ui::SettingsDialog;

namespace {

void leafKeys(const nlohmann::json& j, const std::string& prefix, QStringList& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it.value().is_object()) {
      leafKeys(it.value(), key, out);
    } else if (key != "format") {
      out << QString::fromStdString(key);
    }
  }
}

QString dump(const PipelineConfig& c) { return QString::fromStdString(toJson(c).dump()); }

}  // namespace

class TestSettingsDialog : public QObject {
  Q_OBJECT

 private slots:
  void everyParameterHasAnEditor() {
    SettingsDialog dlg;
    QStringList expected;
    leafKeys(toJson(PipelineConfig{}), "", expected);
    QStringList keys = dlg.keys();
    expected.sort();
    keys.sort();
    QCOMPARE(keys, expected);
    for (const QString& k : keys) {
      QWidget* w = dlg.editor(k);
      QVERIFY2(w != nullptr, qPrintable(k));
      QCOMPARE(w->objectName(), k);
      QVERIFY2(w->toolTip().contains(QStringLiteral("Default:")), qPrintable(k));
      auto* def = dlg.findChild<QLabel*>(k + QStringLiteral(".default"));
      QVERIFY2(def && def->text().startsWith(QStringLiteral("default: ")), qPrintable(k));
    }
  }

  void defaultsAreShown() {
    SettingsDialog dlg;
    QCOMPARE(dlg.findChild<QLabel*>("detector.accVarMax.default")->text(),
             QStringLiteral("default: 0.15"));
    QCOMPARE(dlg.findChild<QLabel*>("oekf.lambda.default")->text(), QStringLiteral("default: 7"));
    QCOMPARE(dlg.findChild<QLabel*>("kf.noise.accBiasWalk.default")->text(),
             QStringLiteral("default: 0.0001"));
    QVERIFY(dlg.editor("kf.noise.gyroNoise")->toolTip().contains(QStringLiteral("rad/s/√Hz")));
  }

  void typedThresholdComesBack() {
    SettingsDialog dlg;
    auto* box = qobject_cast<QDoubleSpinBox*>(dlg.editor("detector.accVarMax"));
    QVERIFY(box);
    box->clear();
    QTest::keyClicks(box, QStringLiteral("0.8"));
    QTest::keyClick(box, Qt::Key_Enter);
    QCOMPARE(dlg.config().detector.accVarMax, 0.8);
    // Scientific notation for the tiny noise densities.
    auto* walk = qobject_cast<QDoubleSpinBox*>(dlg.editor("kf.noise.gyroBiasWalk"));
    walk->clear();
    QTest::keyClicks(walk, QStringLiteral("2e-06"));
    QTest::keyClick(walk, Qt::Key_Enter);
    QCOMPARE(dlg.config().kf.noise.gyroBiasWalk, 2e-6);
    qobject_cast<QCheckBox*>(dlg.editor("kf.zaru"))->setChecked(true);
    qobject_cast<QComboBox*>(dlg.editor("detector.type"))->setCurrentIndex(1);
    qobject_cast<QSpinBox*>(dlg.editor("oekf.skipFirstUpdates"))->setValue(5);
    const PipelineConfig c = dlg.config();
    QVERIFY(c.kf.zaru);
    QCOMPARE(c.detector.type, DetectorType::Shoe);
    QCOMPARE(c.oekf.skipFirstUpdates, 5);
    // Everything untouched keeps its default.
    PipelineConfig expected;
    expected.detector.accVarMax = 0.8;
    expected.kf.noise.gyroBiasWalk = 2e-6;
    expected.kf.zaru = true;
    expected.detector.type = DetectorType::Shoe;
    expected.oekf.skipFirstUpdates = 5;
    QCOMPARE(dump(c), dump(expected));
  }

  void applyEmitsTheConfig() {
    PipelineConfig start;
    start.oekf.kappa = 2.5;
    SettingsDialog dlg(start);
    QSignalSpy spy(&dlg, &SettingsDialog::applied);
    QSignalSpy lang(&dlg, &SettingsDialog::languageChanged);
    dlg.findChild<QComboBox*>("language")->setCurrentIndex(2);
    const auto buttons = dlg.findChildren<QPushButton*>();
    QPushButton* apply = nullptr;
    for (auto* b : buttons) {
      if (b->text().contains(QStringLiteral("Apply"))) apply = b;
    }
    QVERIFY(apply);
    apply->click();
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).value<PipelineConfig>().oekf.kappa, 2.5);
    QCOMPARE(lang.count(), 1);
    QCOMPARE(dlg.language(), QStringLiteral("zh_CN"));
    apply->click();
    QCOMPARE(lang.count(), 1);  // unchanged language: no second signal
  }

  void resetRestoresDefaults() {
    PipelineConfig odd;
    odd.detector.accMin = 8.0;
    odd.oekf.b = 0.9;
    odd.prefilter.enabled = true;
    odd.prefilter.wavelet = "sym4";
    SettingsDialog dlg(odd);
    QCOMPARE(dump(dlg.config()), dump(odd));
    dlg.resetToDefaults();
    QCOMPARE(dump(dlg.config()), dump(PipelineConfig{}));
  }

  void savedProfileLoadsBackIdentical() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("profile.json"));
    PipelineConfig odd;
    odd.detector.gyroMax = 1.1;
    odd.kf.sigmaZupt = 0.02;
    odd.oekf.lambda = 6.5;
    odd.magAiding.enabled = false;
    odd.prefilter.threshold = "sqtwolog";
    SettingsDialog a(odd);
    QString error;
    QVERIFY2(a.saveProfile(path, &error), qPrintable(error));
    // The file is what footnav-cli --config reads.
    QCOMPARE(dump(loadConfigFile(path.toStdString())), dump(odd));
    SettingsDialog b;
    QVERIFY2(b.loadProfile(path, &error), qPrintable(error));
    QCOMPARE(dump(b.config()), dump(odd));
  }

  void unknownKeyIsRefusedByName() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("typo.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"format": "footnav-config/1", "kf": {"sigmaZup": 0.02}})");
    f.close();
    PipelineConfig start;
    start.kf.sigmaZupt = 0.03;
    SettingsDialog dlg(start);
    QString error;
    QVERIFY(!dlg.loadProfile(path, &error));
    QVERIFY2(error.contains(QStringLiteral("kf.sigmaZup")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("typo.json")), qPrintable(error));
    QCOMPARE(dlg.config().kf.sigmaZupt, 0.03);  // fields unchanged
    QVERIFY(!dlg.loadProfile(dir.filePath(QStringLiteral("missing.json")), &error));
    QVERIFY(error.contains(QStringLiteral("missing.json")));
  }

  void outOfRangeValuesAreNamed() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("wide.json"));
    PipelineConfig wide;
    wide.oekf.b = 1.5;  // the dialog holds 0..1
    wide.detector.accVarMax = 0.7;
    saveConfigFile(path.toStdString(), wide);
    SettingsDialog dlg;
    QString error, warning;
    QVERIFY(dlg.loadProfile(path, &error, &warning));
    QVERIFY2(warning.contains(QStringLiteral("oekf.b 1.5 → 1.0")), qPrintable(warning));
    QVERIFY(!warning.contains(QStringLiteral("accVarMax")));
    QCOMPARE(dlg.config().detector.accVarMax, 0.7);  // the rest loaded
    QVERIFY(dlg.loadProfile(path, &error));          // warning optional
    QVERIFY(dlg.loadProfile(path, &error, &warning));
    saveConfigFile(path.toStdString(), PipelineConfig{});
    QVERIFY(dlg.loadProfile(path, &error, &warning));
    QVERIFY(warning.isEmpty());
  }

  void languageChoice() {
    SettingsDialog dlg;
    QCOMPARE(dlg.language(), QString());
    dlg.setLanguage(QStringLiteral("zh_CN"));
    QCOMPARE(dlg.language(), QStringLiteral("zh_CN"));
    dlg.setLanguage(QStringLiteral("xx"));
    QCOMPARE(dlg.language(), QString());
  }
};

QTEST_MAIN(TestSettingsDialog)
#include "tst_settings_dialog.moc"
