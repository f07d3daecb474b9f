// footnav-cli params: one line per row of the parameter table (key, default,
// unit, range, help), the same as JSON with --json, a profile's values beside
// the defaults with --config, and a bad profile refused naming the key.
#include "nav/param_table.hpp"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"

using footnav::testing::runCli;

class TestCliParams : public QObject {
  Q_OBJECT

 private slots:
  void listsEveryRow() {
    const auto r = runCli({QStringLiteral("params")});
    QCOMPARE(r.code, 0);
    const QStringList lines = QString::fromUtf8(r.out).split(u'\n', Qt::SkipEmptyParts);
    QVERIFY(lines.first().startsWith(QStringLiteral("KEY")));
    QStringList rows;
    for (const QString& l : lines.mid(1)) {
      if (!l.startsWith(u'#')) rows << l;
    }
    QCOMPARE(rows.size(), static_cast<qsizetype>(footnav::paramTable().size()));
    for (std::size_t i = 0; i < footnav::paramTable().size(); ++i) {
      const footnav::Param& p = footnav::paramTable()[i];
      const QStringList cells =
          rows[static_cast<qsizetype>(i)].split(QRegularExpression(QStringLiteral("\\s{2,}")));
      QCOMPARE(cells.value(0), QString::fromStdString(p.key));
      QCOMPARE(cells.value(1), QString::fromStdString(footnav::formatParamValue(p.defaultValue)));
      QVERIFY2(rows[static_cast<qsizetype>(i)].endsWith(QString::fromUtf8(p.help)), p.help);
      QVERIFY(rows[static_cast<qsizetype>(i)].contains(QString::fromStdString(p.rangeText())));
    }
    QVERIFY(QString::fromUtf8(r.out).contains(QStringLiteral("\n# KF: Process noise densities\n")));
  }

  void jsonAndProfile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"oekf": {"lambda": 5}})");
    f.close();
    const auto r = runCli(
        {QStringLiteral("params"), QStringLiteral("--json"), QStringLiteral("--config"), path});
    QCOMPARE(r.code, 0);
    const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
    QCOMPARE(rows.size(), static_cast<qsizetype>(footnav::paramTable().size()));
    bool seen = false;
    for (const auto& v : rows) {
      const QJsonObject o = v.toObject();
      QVERIFY(o.contains(QStringLiteral("help")) && o.contains(QStringLiteral("range")));
      if (o[QStringLiteral("key")] == QStringLiteral("oekf.lambda")) {
        QCOMPARE(o[QStringLiteral("default")].toDouble(), 10.0);
        QCOMPARE(o[QStringLiteral("value")].toDouble(), 5.0);
        QCOMPARE(o[QStringLiteral("max")].toDouble(), 1e6);
        seen = true;
      }
    }
    QVERIFY(seen);
    // An out-of-range profile: exit 3 and the sentence naming the key.
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(R"({"detector": {"gyroMax": 99999}})");
    f.close();
    const auto bad = runCli({QStringLiteral("params"), QStringLiteral("--config"), path});
    QCOMPARE(bad.code, 3);
    QVERIFY2(bad.err.contains("detector.gyroMax = 99999 is outside 0..100 rad/s"), bad.err);
    QCOMPARE(runCli({QStringLiteral("params"), QStringLiteral("extra")}).code, 2);
  }
};

QTEST_MAIN(TestCliParams)
#include "tst_cli_params.moc"
