// The settings dialog (issue 6, "Tuning"): a threshold typed in comes back in
// config(); reset restores nav/config.hpp's defaults; a saved profile loads
// back identical; a profile with an unknown key is refused naming the key;
// every parameter of PipelineConfig has an editor with a unit and a default;
// the rows are the parameter table's; a value outside the table's range,
// typed or in a profile, is named with its key and not applied.
#include "ui/settings_dialog.hpp"

#include "nav/config_json.hpp"
#include "nav/param_table.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTabWidget>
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
    QCOMPARE(dlg.findChild<QLabel*>("oekf.lambda.default")->text(), QStringLiteral("default: 10"));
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

  void outOfRangeProfileIsRefusedByKey() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("wide.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"detector": {"accVarMax": 0.7}, "oekf": {"b": 1.5}})");
    f.close();
    PipelineConfig start;
    start.detector.accVarMax = 0.3;
    SettingsDialog dlg(start);
    QString error;
    QVERIFY(!dlg.loadProfile(path, &error));
    QVERIFY2(error.contains(QStringLiteral("oekf.b = 1.5 is outside 0..1")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("wide.json")), qPrintable(error));
    QCOMPARE(dump(dlg.config()), dump(start));  // nothing of the file applied
  }

  void rowsComeFromTheTable() {
    SettingsDialog dlg;
    QStringList tableKeys;
    for (const Param& p : paramTable()) tableKeys << QString::fromStdString(p.key);
    QCOMPARE(dlg.keys().size(), static_cast<qsizetype>(paramTable().size()));
    QCOMPARE(dlg.keys(), tableKeys);  // in the table's order
    // Each row shows the table's label, unit and help under its page.
    const Param* p = findParam("detector.gyroMax");
    QStringList texts;
    for (auto* l : dlg.findChildren<QLabel*>()) texts << l->text();
    QVERIFY(texts.contains(QString::fromUtf8(p->label)));
    QVERIFY(texts.contains(QString::fromUtf8(p->help)));
    QVERIFY(dlg.editor(QStringLiteral("detector.gyroMax"))
                ->toolTip()
                .contains(QStringLiteral("Allowed: 0..100 rad/s")));
    auto* tabs = dlg.findChild<QTabWidget*>();
    QStringList pages;
    for (const Param& q : paramTable()) {
      if (!pages.contains(QString::fromUtf8(q.page))) pages << QString::fromUtf8(q.page);
    }
    QCOMPARE(tabs->count(), pages.size());
    for (int i = 0; i < tabs->count(); ++i) QCOMPARE(tabs->tabText(i), pages[i]);
  }

  void typedOutOfRangeIsNamedAndNotApplied() {
    PipelineConfig start;
    start.detector.gyroMax = 0.3;
    SettingsDialog dlg(start);
    QSignalSpy spy(&dlg, &SettingsDialog::applied);
    auto* box = qobject_cast<QDoubleSpinBox*>(dlg.editor("detector.gyroMax"));
    qobject_cast<QTabWidget*>(dlg.findChild<QTabWidget*>())->setCurrentIndex(2);  // Detector
    QVERIFY(box);
    dlg.show();
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("99999"));
    QTest::keyClick(box, Qt::Key_Enter);
    const QString sentence = dlg.rangeError();
    QVERIFY2(sentence.contains(QStringLiteral("detector.gyroMax = 99999 is outside 0..100 rad/s")),
             qPrintable(sentence));
    QVERIFY(dlg.isVisible());  // Enter did not close the dialog over the sentence
    auto* shown = dlg.findChild<QLabel*>(QStringLiteral("rangeError"));
    QVERIFY(shown && shown->isVisible());
    QCOMPARE(shown->text(), sentence);
    if (qEnvironmentVariableIsSet("FOOTNAV_KEEP_SETTINGS")) {  // to look at it
      dlg.resize(900, 700);
      dlg.grab().save(qEnvironmentVariable("FOOTNAV_KEEP_SETTINGS"));
    }
    QCOMPARE(box->value(), 0.3);                // the editor shows what stays
    QCOMPARE(dump(dlg.config()), dump(start));  // the config is unchanged
    // Apply does not carry the refused value either.
    for (auto* b : dlg.findChildren<QPushButton*>()) {
      if (b->text().contains(QStringLiteral("Apply"))) b->click();
    }
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).value<PipelineConfig>().detector.gyroMax, 0.3);
    // A negative noise density: the range has no upper end.
    auto* sigma = qobject_cast<QDoubleSpinBox*>(dlg.editor("kf.sigmaZupt"));
    sigma->setFocus();
    sigma->selectAll();
    QTest::keyClicks(sigma, QStringLiteral("-1"));
    QTest::keyClick(sigma, Qt::Key_Enter);
    QVERIFY2(dlg.rangeError().contains(QStringLiteral("kf.sigmaZupt = -1 is below 0 m/s")),
             qPrintable(dlg.rangeError()));
    QCOMPARE(dlg.config().kf.sigmaZupt, start.kf.sigmaZupt);
    // An integer out of its range.
    auto* level = qobject_cast<QSpinBox*>(dlg.editor("prefilter.level"));
    level->setFocus();
    level->selectAll();
    QTest::keyClicks(level, QStringLiteral("40"));
    QTest::keyClick(level, Qt::Key_Enter);
    QVERIFY2(dlg.rangeError().contains(QStringLiteral("prefilter.level = 40 is outside 1..12")),
             qPrintable(dlg.rangeError()));
    QCOMPARE(dlg.config().prefilter.level, start.prefilter.level);
    // A good value clears the sentence and is taken.
    level->selectAll();
    QTest::keyClicks(level, QStringLiteral("2"));
    QTest::keyClick(level, Qt::Key_Enter);
    QCOMPARE(dlg.config().prefilter.level, 2);
    QVERIFY(dlg.rangeError().isEmpty());
    QVERIFY(!shown->isVisible());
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
