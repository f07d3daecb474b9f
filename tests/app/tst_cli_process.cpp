// footnav-cli simulate and process end to end, as a researcher scripts them:
// exit codes, the footnav-metrics/1 JSON, track files, byte-identical reruns.
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "cli_run.hpp"

class TestCliProcess : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir m_dir;

  using Run = footnav::testing::CliRun;
  static Run cli(const QStringList& args) { return footnav::testing::runCli(args, 120000); }

  QString path(const QString& name) const { return m_dir.filePath(name); }
  static QString data(const QString& rel) { return QStringLiteral(FOOTNAV_TEST_DATA "/") + rel; }

  static QByteArray sha(const QString& file) {
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
  }

 private slots:
  void initTestCase() {
    QVERIFY(m_dir.isValid());
    const Run r = cli({"simulate", "--route", "paper", "--out", path("walk.csv"), "--truth",
                       path("truth.csv"), "--seed", "4"});
    QCOMPARE(r.code, 0);
    QVERIFY(QFile::exists(path("walk.csv")));
  }

  void processPrintsTable4Json() {
    const Run r = cli({"process", path("walk.csv"), "--truth", path("truth.csv"), "--json", "--out",
                       path("out1")});
    QCOMPARE(r.code, 0);
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &pe);
    QCOMPARE(pe.error, QJsonParseError::NoError);
    const QJsonObject m = doc.object();
    QCOMPARE(m["format"].toString(), QStringLiteral("footnav-metrics/1"));
    QVERIFY(m["log"].toObject()["samples"].toInt() > 1000);
    QVERIFY(m["zupt"].toObject()["intervals"].toInt() >= 10);
    for (const char* f : {"ins", "kf", "oekf"}) {
      const QJsonObject e = m["filters"].toObject()[f].toObject()["error"].toObject();
      QVERIFY2(e.contains("east") && e.contains("north") && e.contains("cep95_m"), f);
      const double rmse = e["east"].toObject()["rmse_m"].toDouble();
      QVERIFY(rmse <= e["east"].toObject()["max_m"].toDouble() -
                          std::min(0.0, e["east"].toObject()["min_m"].toDouble()) + 1e-9);
      QCOMPARE(e["east"].toObject()["confidence_pct"].toDouble() +
                   e["east"].toObject()["residual_rate_pct"].toDouble(),
               100.0);
    }
    const double oekf =
        m["filters"].toObject()["oekf"].toObject()["error"].toObject()["rmse_2d_m"].toDouble();
    QVERIFY2(oekf < 0.05, qPrintable(QString::number(oekf)));
    for (const char* f : {"track_ins.csv", "track_kf.csv", "track_oekf.csv", "zupt.csv"}) {
      QVERIFY2(QFile::exists(path("out1/") + f), f);
    }
    QFile t(path("out1/track_oekf.csv"));
    QVERIFY(t.open(QIODevice::ReadOnly));
    const QByteArray head = t.read(4096);
    QVERIFY(head.contains("# config: {"));
    QVERIFY(head.contains("\nt,x,y,z,vx,vy,vz,roll,pitch,yaw,zupt\n"));
  }

  void sameInputGivesByteIdenticalTracks() {
    const Run a =
        cli({"process", path("walk.csv"), "--truth", path("truth.csv"), "--out", path("d1")});
    const Run b =
        cli({"process", path("walk.csv"), "--truth", path("truth.csv"), "--out", path("d2")});
    QCOMPARE(a.code, 0);
    QCOMPARE(b.code, 0);
    for (const char* f : {"track_ins.csv", "track_kf.csv", "track_oekf.csv", "zupt.csv"}) {
      QVERIFY2(!sha(path("d1/") + f).isEmpty(), f);
      QCOMPARE(sha(path("d1/") + f), sha(path("d2/") + f));
    }
  }

  // Issue 14: a simulated office plan, a consumer gyro, the map estimator.
  void mapEstimatorOnASimulatedPlan() {
    const Run sim = cli({"simulate", "--floor", "office", "--floor-length", "150", "--seed", "2",
                         "--plan-out", path("plan.png"), "--noise", "consumer", "--no-magnetometer",
                         "--out", path("fwalk.csv"), "--truth", path("ftruth.csv")});
    QCOMPARE(sim.code, 0);
    QVERIFY(QFile::exists(path("plan.png.footnav.json")));
    const QByteArray err = sim.err;
    const int at = err.indexOf("--start ");
    QVERIFY(at >= 0);
    const QString start = QString::fromUtf8(err.mid(at + 8).split('\n').first()).trimmed();
    const QStringList args = {"process", path("fwalk.csv"), "--truth", path("ftruth.csv"),
                              "--plan",  path("plan.png"),  "--start", start,
                              "--json"};
    const Run a = cli(args + QStringList{"--out", path("m1")});
    QCOMPARE(a.code, 0);
    const QJsonObject map =
        QJsonDocument::fromJson(a.out).object()["filters"].toObject()["map"].toObject();
    QVERIFY(map.contains("error"));
    QCOMPARE(map["particles"].toInt(), 1000);
    QVERIFY(map["strides"].toInt() > 100);
    QVERIFY(map.contains("resamplings") && map.contains("reinitialisations"));
    const double rmse = map["error"].toObject()["rmse_2d_m"].toDouble();
    QVERIFY2(rmse < 0.5, qPrintable(QString::number(rmse)));
    QVERIFY(QFile::exists(path("m1/track_map.csv")));
    const Run b = cli(args + QStringList{"--out", path("m2")});
    QCOMPARE(b.code, 0);
    QCOMPARE(sha(path("m1/track_map.csv")), sha(path("m2/track_map.csv")));
    // Usage: --start without --plan, a malformed --start, a plan without calibration.
    QCOMPARE(cli({"process", path("fwalk.csv"), "--start", "1,2,3"}).code, 2);
    QCOMPARE(cli({"process", path("fwalk.csv"), "--plan", path("plan.png"), "--start", "1,2"}).code,
             2);
    QFile::copy(path("plan.png"), path("bare.png"));
    const Run bare =
        cli({"process", path("fwalk.csv"), "--plan", path("bare.png"), "--start", start});
    QCOMPARE(bare.code, 3);
    QVERIFY(bare.err.contains("bare.png.footnav.json"));
  }

  void foreignLayoutsWithTruthAndCheckpoints() {
    const Run ucr =
        cli({"process", data("ucr-constrained-zupt-fgo/imuMeasRight.csv"), "--truth",
             data("ucr-constrained-zupt-fgo/positionGt.csv"), "--foot", "right", "--json"});
    QCOMPARE(ucr.code, 0);
    const QJsonObject m = QJsonDocument::fromJson(ucr.out).object();
    QCOMPARE(m["log"].toObject()["rate_hz"].toDouble(), 60.0);
    const QJsonObject oekf = m["filters"].toObject()["oekf"].toObject();
    QCOMPARE(oekf["aligned"].toString(), QStringLiteral("heading@1m"));
    QVERIFY(oekf["error"].toObject()["mean_2d_m"].toDouble() < 0.2);

    QFile cp(path("loop.csv"));
    QVERIFY(cp.open(QIODevice::WriteOnly));
    cp.write("x,y,label\n0,0,start\n0,0,end\n");
    cp.close();
    const Run xio = cli({"process", data("xio-gait-tracking/short_walk.csv"), "--checkpoints",
                         path("loop.csv"), "--json"});
    QCOMPARE(xio.code, 0);
    const QJsonObject x = QJsonDocument::fromJson(xio.out).object();
    QVERIFY(x["log"].toObject()["skipped_rows"].toInt() >= 205);    // exact duplicate rows
    QCOMPARE(x["log"].toObject()["impulses_replaced"].toInt(), 0);  // a real walk has none
    const QJsonObject e = x["filters"].toObject()["oekf"].toObject()["error"].toObject();
    QVERIFY(e["final_m"].toDouble() < 0.5);
    QCOMPARE(e["checkpoints_m"].toArray().size(), 2);
  }

  void badInputNamesFileAndLine() {
    QFile f(path("bad.csv"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("# footnav log v1\nt,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,zz,9.8,0,0,0\n");
    f.close();
    const Run r = cli({"process", path("bad.csv")});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("bad.csv:4"), r.err.constData());
    QVERIFY(r.out.isEmpty());
    const Run missing = cli({"process", path("nope.csv")});
    QCOMPARE(missing.code, 3);
    QVERIFY(missing.err.contains("nope.csv"));
  }

  void usageErrorsExitTwo() {
    QCOMPARE(cli({"process"}).code, 2);
    QCOMPARE(cli({"process", path("walk.csv"), "--filters", "ekf"}).code, 2);
    QCOMPARE(cli({"process", path("walk.csv"), "--bogus"}).code, 2);
    QCOMPARE(cli({"simulate", "--route", "paper"}).code, 2);
    QCOMPARE(cli({"frobnicate"}).code, 2);
    const Run help = cli({"process", "--help"});
    QCOMPARE(help.code, 0);
    QVERIFY(help.out.contains("--truth"));
    QCOMPARE(
        cli({"simulate", "--route", "nowhere", "--out", path("x.csv"), "--truth", path("y.csv")})
            .code,
        3);
  }

  // Issue 12's simulator: grades, gaits and the new faults from the command
  // line; gaps leave NaN rows, which process reads as missing samples (a
  // gap it holds over, counted), with or without --skip-bad-rows.
  void simulateRealisticWalksAndGaps() {
    const Run r = cli({"simulate", "--route", "square", "--gait", "fast", "--noise", "consumer",
                       "--rate", "200", "--outliers", "gaps=1,gap_kind=nan,spikes=3,spike_len=2",
                       "--out", path("real.csv"), "--truth", path("real_truth.csv")});
    QCOMPARE(r.code, 0);
    QFile log(path("real.csv"));
    QVERIFY(log.open(QIODevice::ReadOnly));
    const QByteArray head = log.read(4096);
    QVERIFY2(head.contains("noise=consumer") || head.contains("consumer"), head.constData());
    QVERIFY2(head.contains("gaps=1"), head.constData());
    const Run plain =
        cli({"process", path("real.csv"), "--truth", path("real_truth.csv"), "--json"});
    QCOMPARE(plain.code, 0);
    const QJsonObject plog = QJsonDocument::fromJson(plain.out).object()["log"].toObject();
    QVERIFY2(plog["missing_rows"].toInt() > 0, plain.out.constData());
    QVERIFY2(plog["gaps"].toInt() >= 1, plain.out.constData());
    const Run skip = cli({"process", path("real.csv"), "--truth", path("real_truth.csv"),
                          "--skip-bad-rows", "--json"});
    QCOMPARE(skip.code, 0);
    QFile g(path("gait.json"));
    QVERIFY(g.open(QIODevice::WriteOnly));
    g.write(R"({"preset": "normal", "shockG": 15, "running": true})");
    g.close();
    QCOMPARE(cli({"simulate", "--route", "paper", "--gait", path("gait.json"), "--out",
                  path("g.csv"), "--truth", path("gt.csv")})
                 .code,
             0);
    QFile badGait(path("badgait.json"));
    QVERIFY(badGait.open(QIODevice::WriteOnly));
    badGait.write(R"({"shockGee": 15})");
    badGait.close();
    const Run bad = cli({"simulate", "--route", "paper", "--gait", path("badgait.json"), "--out",
                         path("g.csv"), "--truth", path("gt.csv")});
    QCOMPARE(bad.code, 3);
    QVERIFY2(bad.err.contains("shockGee"), bad.err.constData());
    QCOMPARE(cli({"simulate", "--route", "paper", "--gait", "hopping", "--out", path("g.csv"),
                  "--truth", path("gt.csv")})
                 .code,
             3);
    QCOMPARE(cli({"simulate", "--route", "paper", "--speed", "9", "--out", path("g.csv"), "--truth",
                  path("gt.csv")})
                 .code,
             2);
    QCOMPARE(cli({"simulate", "--route", "paper", "--outliers", "gap_kind=later", "--out",
                  path("g.csv"), "--truth", path("gt.csv")})
                 .code,
             2);
  }

  void configFileIsAppliedAndValidated() {
    QFile c(path("cfg.json"));
    QVERIFY(c.open(QIODevice::WriteOnly));
    c.write(R"({"detector": {"type": "shoe", "shoeGamma": 100000}})");
    c.close();
    const Run ok = cli({"process", path("walk.csv"), "--config", path("cfg.json"), "--json",
                        "--out", path("cfgout")});
    QCOMPARE(ok.code, 0);
    QFile t(path("cfgout/track_kf.csv"));
    QVERIFY(t.open(QIODevice::ReadOnly));
    QVERIFY(t.read(4096).contains("\"type\":\"shoe\""));
    QFile bad(path("badcfg.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write(R"({"detector": {"tpye": "shoe"}})");
    bad.close();
    const Run r = cli({"process", path("walk.csv"), "--config", path("badcfg.json")});
    QCOMPARE(r.code, 3);
    QVERIFY2(r.err.contains("detector.tpye"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestCliProcess)
#include "tst_cli_process.moc"
