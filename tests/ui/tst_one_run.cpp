// Issue 13, "one run, everywhere": `footnav FILE --export DIR` (the window's
// own worker) and `footnav-cli process FILE --out DIR` give the same track
// files, byte for byte, and the same footnav-metrics/1 object (timing aside),
// for every file in tests/data and a simulated walk; a file one refuses the
// other refuses too.
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

struct Ran {
  int code = -1;
  QByteArray out, err;
};

Ran run(const QString& program, const QStringList& args) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  // The window reads its saved parameters: a fresh store, so both use the defaults.
  env.insert(QStringLiteral("XDG_CONFIG_HOME"),
             QDir::tempPath() + QStringLiteral("/footnav-one-run"));
  p.setProcessEnvironment(env);
  p.start(program, args);
  Ran r;
  if (!p.waitForFinished(600000)) return r;
  r.code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QJsonObject withoutTiming(QJsonObject o) {
  o.remove(QStringLiteral("processing"));
  return o;
}

}  // namespace

class TstOneRun : public QObject {
  Q_OBJECT
 private slots:
  void windowExportEqualsProcess_data();
  void windowExportEqualsProcess();
};

void TstOneRun::windowExportEqualsProcess_data() {
  QTest::addColumn<QString>("file");
  QTest::addColumn<QStringList>("extra");  // given to both
  QDirIterator it(QStringLiteral(FOOTNAV_TEST_DATA), QDir::Files, QDirIterator::Subdirectories);
  QStringList files;
  while (it.hasNext()) files << it.next();
  files.sort();
  for (const QString& f : files) {
    const QString lower = f.toLower();
    if (lower.endsWith(QLatin1String(".md")) || lower.contains(QLatin1String("license")))
      continue;  // the data's documentation
    QTest::newRow(qPrintable(QDir(QStringLiteral(FOOTNAV_TEST_DATA)).relativeFilePath(f)))
        << f << QStringList();
  }
  // A simulated walk, written by the CLI's simulator.
  static QTemporaryDir simDir;
  const QString sim = simDir.filePath(QStringLiteral("sim.csv"));
  const Ran s = run(QStringLiteral(FOOTNAV_CLI),
                    {QStringLiteral("simulate"), QStringLiteral("--route"),
                     QStringLiteral("square"), QStringLiteral("--out"), sim,
                     QStringLiteral("--truth"), simDir.filePath(QStringLiteral("sim_truth.csv"))});
  if (s.code == 0) QTest::newRow("simulated square") << sim << QStringList();
  // A simulated office with its plan: the map estimator's track too (issue 13).
  const QString office = simDir.filePath(QStringLiteral("office.csv"));
  const QString plan = simDir.filePath(QStringLiteral("office.png"));
  const QString truth = simDir.filePath(QStringLiteral("office_truth.csv"));
  const Ran o =
      run(QStringLiteral(FOOTNAV_CLI),
          {QStringLiteral("simulate"), QStringLiteral("--floor"), QStringLiteral("office"),
           QStringLiteral("--floor-length"), QStringLiteral("80"),
           QStringLiteral("--no-magnetometer"), QStringLiteral("--out"), office,
           QStringLiteral("--truth"), truth, QStringLiteral("--plan-out"), plan});
  if (o.code == 0) {
    QTest::newRow("simulated office with plan")
        << office << QStringList{QStringLiteral("--truth"), truth, QStringLiteral("--plan"), plan};
  }
}

void TstOneRun::windowExportEqualsProcess() {
  QFETCH(QString, file);
  QFETCH(QStringList, extra);
  QTemporaryDir dir;
  const QString cliOut = dir.filePath(QStringLiteral("cli"));
  const QString guiOut = dir.filePath(QStringLiteral("window"));
  const Ran cli = run(QStringLiteral(FOOTNAV_CLI),
                      QStringList{QStringLiteral("process"), file, QStringLiteral("--out"), cliOut,
                                  QStringLiteral("--json")} +
                          extra);
  const Ran gui = run(QStringLiteral(FOOTNAV_GUI),
                      QStringList{file, QStringLiteral("--export"), guiOut} + extra);
  if (cli.code != 0) {
    // Refused by `process` (a truth file, a parameter file, raw6 without a
    // rate...): the window refuses it too, with a sentence.
    QVERIFY2(gui.code != 0,
             qPrintable(QStringLiteral("the window exported what process refused: ") +
                        QString::fromUtf8(cli.err)));
    QVERIFY2(!gui.err.trimmed().isEmpty(), "the window refused without saying why");
    return;
  }
  QVERIFY2(gui.code == 0, gui.err.constData());
  const QStringList tracks = QDir(cliOut).entryList({QStringLiteral("*.csv")}, QDir::Files);
  QVERIFY(tracks.contains(QStringLiteral("track_oekf.csv")));
  if (extra.contains(QStringLiteral("--plan")))
    QVERIFY(tracks.contains(QStringLiteral("track_map.csv")));
  for (const QString& t : tracks) {
    const QByteArray a = readAll(cliOut + '/' + t);
    const QByteArray b = readAll(guiOut + '/' + t);
    QVERIFY2(!a.isEmpty(), qPrintable(t));
    QVERIFY2(a == b,
             qPrintable(
                 QStringLiteral("%1 differs (%2 vs %3 bytes)").arg(t).arg(a.size()).arg(b.size())));
  }
  const QJsonObject m1 = withoutTiming(QJsonDocument::fromJson(cli.out).object());
  const QJsonObject m2 = withoutTiming(
      QJsonDocument::fromJson(readAll(guiOut + QStringLiteral("/metrics.json"))).object());
  QVERIFY(!m1.isEmpty());
  QVERIFY2(m1 == m2, qPrintable(QString::fromUtf8(QJsonDocument(m1).toJson()) +
                                QStringLiteral("\n-- vs --\n") +
                                QString::fromUtf8(QJsonDocument(m2).toJson())));
  QVERIFY(QFileInfo(guiOut + QStringLiteral("/report.pdf")).size() > 1000);
}

QTEST_GUILESS_MAIN(TstOneRun)
#include "tst_one_run.moc"
