// footnav-cli process: the whole pipeline over a walk log (cli.md).
#include "app/cli/common.hpp"
#include "app/cli/metrics_table.hpp"
#include "app/plan_walls.hpp"
#include "app/run_host.hpp"
#include "app/walk_file.hpp"
#include "nav/config_json.hpp"

#include <cmath>
#include <cstdio>
#include <future>
#include <optional>
#include <string>

namespace footnav::cli {
namespace {

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption truth(
      "truth", "Reference trajectory (footnav truth or UCR positionGt.csv).", "TRUTH");
  const QCommandLineOption checkpoints("checkpoints", "Checkpoint file (x,y[,label]).", "CSV");
  const QCommandLineOption out("out", "Write DIR/track_<filter>.csv and DIR/zupt.csv.", "DIR");
  const QCommandLineOption config("config", "Parameters (the JSON the window's settings save).",
                                  "JSON");
  const QCommandLineOption filters("filters", "Filters to run: any of ins,kf,oekf.", "LIST",
                                   "ins,kf,oekf");
  const QCommandLineOption json("json", "Print the footnav-metrics/1 JSON object.");
  const QCommandLineOption heading("heading", "Starting heading in degrees (overrides all).",
                                   "DEG");
  const QCommandLineOption format(
      "format",
      "Force the layout: footnav, xio, ucr, gaitmap, openshoe, raw6, x-imu3, fnb1, text, "
      "openshoe-stream (default: told by content).",
      "FMT", "auto");
  const QCommandLineOption foot(
      "foot", "Which foot: the truth's columns (UCR, gaitmap) and a two-foot log's sensor.", "FOOT",
      "left");
  const QCommandLineOption rate("rate", "Sample rate of a log without time stamps (raw6), Hz.",
                                "HZ");
  const QCommandLineOption skipBad("skip-bad-rows",
                                   "Skip (and count) unparsable rows instead of failing.");
  const QCommandLineOption plan(
      "plan", "Floor plan image (calibrated: PLAN.footnav.json beside it); runs the map estimator.",
      "PLAN");
  const QCommandLineOption start(
      "start",
      "Where the walk starts on the plan: x,y in metres, walking direction in degrees CCW "
      "from east (default: the truth's first point and yaw).",
      "X,Y,YAW_DEG");
  const QCommandLineOption threshold("wall-threshold",
                                     "Grey level (0-255) below which a plan pixel is a wall.", "N",
                                     QString::number(app::kDefaultWallThreshold));
  const QCommandLineOption particles("map-particles", "Particles of the map estimator.", "N",
                                     "1000");
  const QCommandLineOption mapSeed("map-seed", "Random seed of the map estimator.", "N", "1");
  const QCommandLineOption mapSource("map-source", "Estimator the map filter follows: ins or oekf.",
                                     "NAME",
                                     map::MapConfig{}.source == EstimatorId::Oekf ? "oekf" : "ins");
  p.addOptions({truth, checkpoints, out, config, filters, json, heading, format, foot, rate,
                skipBad, plan, start, threshold, particles, mapSeed, mapSource});
  p.addPositionalArgument(
      "LOG",
      "Walk log (footnav CSV v1, x-io NGIMU, UCR, gaitmap, OpenShoe or raw6 layout) or a "
      "capture of a foot module's bytes (FNRAW1, FNB1, text protocol, OpenShoe, x-IMU3).");
  if (auto rc = parseArgs(
          p, args, "Run prefilter, attitude fusion, ZUPT, INS, KF and OEKF over a walk log."))
    return *rc;
  const QString cmd = QStringLiteral("process");
  if (p.positionalArguments().size() != 1) return usageError(cmd, "expects exactly one LOG");

  app::RunSetup setup;
  setup.logName = p.positionalArguments().first().toStdString();
  const QString fl = p.value(foot).toLower();
  if (fl != "left" && fl != "right") return usageError(cmd, "--foot takes left or right");
  const io::Foot whichFoot = fl == "right" ? io::Foot::Right : io::Foot::Left;
  if (const QString err = parseFilterList(p.value(filters), setup.filters); !err.isEmpty()) {
    return usageError(cmd, err);
  }
  if (p.isSet(heading)) {
    if (const QString e = parseHeading(p.value(heading), setup.headingDeg); !e.isEmpty())
      return usageError(cmd, e);
  }
  std::optional<map::MapStart> givenStart;
  if (p.isSet(start)) {
    const QStringList parts = p.value(start).split(',');
    bool okX = false, okY = false, okYaw = false;
    if (parts.size() == 3) {
      map::MapStart ms;
      ms.position = map::Vec2(parts[0].toDouble(&okX), parts[1].toDouble(&okY));
      ms.yawDeg = parts[2].toDouble(&okYaw);
      if (okX && okY && okYaw && ms.position.allFinite() && std::isfinite(ms.yawDeg))
        givenStart = ms;
    }
    if (!givenStart) return usageError(cmd, "--start takes X,Y,YAW_DEG (three numbers)");
  }
  if ((p.isSet(start) || p.isSet(particles) || p.isSet(mapSeed) || p.isSet(mapSource)) &&
      !p.isSet(plan)) {
    return usageError(cmd, "--start, --map-particles, --map-seed and --map-source need --plan");
  }
  bool okNum = false;
  const int wallThreshold = p.value(threshold).toInt(&okNum);
  if (!okNum || wallThreshold < 1 || wallThreshold > 256)
    return usageError(cmd, "--wall-threshold takes a grey level from 1 to 256");
  const QString src = p.value(mapSource).toLower();
  if (src != "ins" && src != "oekf") return usageError(cmd, "--map-source takes ins or oekf");
  setup.mapConfig = map::MapConfig::following(src == "oekf" ? EstimatorId::Oekf : EstimatorId::Ins);
  setup.mapConfig.particles = p.value(particles).toInt(&okNum);
  if (!okNum || setup.mapConfig.particles < 1 || setup.mapConfig.particles > 100000)
    return usageError(cmd, "--map-particles takes a whole number from 1 to 100000");
  setup.mapConfig.seed = p.value(mapSeed).toULongLong(&okNum);
  if (!okNum) return usageError(cmd, "--map-seed takes a non-negative integer");
  if (p.isSet(plan)) {
    QString why;
    setup.walls = app::loadPlanWalls(p.value(plan), wallThreshold, &why);
    if (!setup.walls) return inputError(cmd, why.toStdString());
    setup.planName = p.value(plan).toStdString();
  }
  io::ReadOptions ro;
  try {
    ro.format = io::logFormatFromString(p.value(format).toStdString());
  } catch (const std::invalid_argument& e) {
    return usageError(cmd, e.what());
  }
  ro.skipBadRows = p.isSet(skipBad);
  ro.foot = whichFoot;
  if (p.isSet(rate)) {
    bool ok = false;
    ro.rateHz = p.value(rate).toDouble(&ok);
    if (!ok || !(ro.rateHz > 0.0)) return usageError(cmd, "--rate takes a positive number of Hz");
  }

  app::WalkFile file;
  try {
    if (p.isSet(config)) {
      setup.config = loadConfigFile(p.value(config).toStdString());
      setup.configSource = p.value(config).toStdString();
    }
    app::WalkFileRequest req;
    req.path = setup.logName;
    req.read = ro;
    if (p.isSet(truth)) req.truthPath = p.value(truth).toStdString();
    if (p.isSet(checkpoints)) req.checkpointsPath = p.value(checkpoints).toStdString();
    file = app::loadWalkFile(req);  // cli.md: references only where named
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  const io::WalkLog& log = file.log;
  setup.truth = std::move(file.truth);
  setup.checkpoints = std::move(file.checkpoints);
  for (const auto& n : file.notices) std::fprintf(stderr, "warning: %s\n", n.c_str());
  if (log.samples.empty()) return inputError(cmd, setup.logName + ": the log holds no samples");
  if (setup.walls) {
    setup.mapStart = givenStart ? givenStart : app::mapStartFromTruth(setup.truth);
    if (!setup.mapStart) {
      return usageError(cmd, "--plan needs --start X,Y,YAW_DEG (or a truth with a yaw column)");
    }
  }
  for (const auto& w : log.stats.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

  app::RunStats stats;
  app::RunCollector run = app::runLog(log, setup, stats);
  const bool aligned = stats.headingAligned;
  // The track files are written while the metrics are computed: both only read `run`.
  std::future<void> written;
  if (p.isSet(out)) {
    written =
        std::async(std::launch::async, [&run, &setup, aligned, dir = p.value(out).toStdString()] {
          app::writeOutputs(dir, run, setup, aligned);
        });
  }
  const nlohmann::json metrics = app::metricsJson(run, setup, stats);
  if (written.valid()) {
    try {
      written.get();
    } catch (const std::exception& e) {
      return inputError(cmd, e.what());
    }
  }
  if (p.isSet(json)) {
    std::printf("%s\n", metrics.dump(2).c_str());
  } else {
    printMetricsTable(metrics);
  }
  return kExitOk;
}

const Registrar kRegistrar("process", "Run INS, KF and OEKF over a walk log; Table 4 metrics.",
                           run);

}  // namespace
}  // namespace footnav::cli
