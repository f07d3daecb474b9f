// footnav-cli simulate: a synthetic walk and its ground truth (cli.md).
#include "app/cli/common.hpp"
#include "app/plan_walls.hpp"
#include "nav/io/log_io.hpp"
#include "nav/map/scenario.hpp"
#include "nav/sim/simulator.hpp"

#include <nlohmann/json.hpp>

#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <span>
#include <type_traits>

namespace footnav::cli {
namespace {

nlohmann::json readJsonObject(const std::string& path, const char* what) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the " + what + " file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) {
    throw std::invalid_argument(path + ": the " + std::string(what) + " must be a JSON object");
  }
  return j;
}

/// Sets the named fields of a JSON object ("preset" excepted); unknown keys and
/// non-numbers are errors naming the key.
template <typename Field>
void applyFields(const nlohmann::json& j, const std::string& path, const char* what,
                 std::span<const Field, std::dynamic_extent> fields) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (it.key() == "preset") continue;
    bool known = false;
    for (const auto& [name, ptr] : fields) {
      if (it.key() != name) continue;
      known = true;
      using T = std::remove_pointer_t<decltype(ptr)>;
      if constexpr (std::is_same_v<T, bool>) {
        if (!it.value().is_boolean())
          throw std::invalid_argument(path + ": '" + name + "' must be true or false");
        *ptr = it.value().get<bool>();
      } else {
        if (!it.value().is_number())
          throw std::invalid_argument(path + ": '" + name + "' must be a number");
        *ptr = it.value().get<double>();
      }
    }
    if (!known) {
      throw std::invalid_argument(path + ": unknown " + std::string(what) + " key '" + it.key() +
                                  "'");
    }
  }
}

std::string presetOf(const nlohmann::json& j, const std::string& path, const char* fallback) {
  if (!j.contains("preset")) return fallback;
  if (!j["preset"].is_string()) throw std::invalid_argument(path + ": 'preset' must be a name");
  return j["preset"].get<std::string>();
}

/// --noise JSON: any NoiseModel field by name, the rest from "preset" (default paper).
sim::NoiseModel noiseFromJson(const std::string& path) {
  const nlohmann::json j = readJsonObject(path, "noise");
  sim::NoiseModel n = sim::NoiseModel::preset(presetOf(j, path, "paper"));
  const std::pair<const char*, double*> fields[] = {{"accNoiseDensity", &n.accNoiseDensity},
                                                    {"gyrNoiseDensity", &n.gyrNoiseDensity},
                                                    {"accBiasInstability", &n.accBiasInstability},
                                                    {"gyrBiasInstability", &n.gyrBiasInstability},
                                                    {"biasCorrelationTime", &n.biasCorrelationTime},
                                                    {"accRandomWalk", &n.accRandomWalk},
                                                    {"gyrRandomWalk", &n.gyrRandomWalk},
                                                    {"accTurnOnBias", &n.accTurnOnBias},
                                                    {"gyrTurnOnBias", &n.gyrTurnOnBias},
                                                    {"accQuantum", &n.accQuantum},
                                                    {"gyrQuantum", &n.gyrQuantum},
                                                    {"accRange", &n.accRange},
                                                    {"gyrRange", &n.gyrRange},
                                                    {"magRange", &n.magRange},
                                                    {"magNoise", &n.magNoise},
                                                    {"accScaleFactor", &n.accScaleFactor},
                                                    {"gyrScaleFactor", &n.gyrScaleFactor},
                                                    {"accMisalignment", &n.accMisalignment},
                                                    {"gyrMisalignment", &n.gyrMisalignment},
                                                    {"gyrGSensitivity", &n.gyrGSensitivity}};
  applyFields<std::pair<const char*, double*>>(j, path, "noise", fields);
  return n;
}

/// --gait JSON: any GaitConfig field by name, the rest from "preset" (default paper).
sim::GaitConfig gaitFromJson(const std::string& path) {
  const nlohmann::json j = readJsonObject(path, "gait");
  sim::GaitConfig g = sim::GaitConfig::preset(presetOf(j, path, "paper"));
  const std::pair<const char*, double*> fields[] = {
      {"strideLength", &g.strideLength},
      {"strideTime", &g.strideTime},
      {"stanceFraction", &g.stanceFraction},
      {"runStrideLength", &g.runStrideLength},
      {"runStrideTime", &g.runStrideTime},
      {"runStanceFraction", &g.runStanceFraction},
      {"turnInPlaceSeconds", &g.turnInPlaceSeconds},
      {"swingHeight", &g.swingHeight},
      {"heelOffPitchDeg", &g.heelOffPitchDeg},
      {"swingRollDeg", &g.swingRollDeg},
      {"mountRollDeg", &g.mountRollDeg},
      {"mountPitchDeg", &g.mountPitchDeg},
      {"loadingFraction", &g.loadingFraction},
      {"heelRiseFraction", &g.heelRiseFraction},
      {"strikePitchDeg", &g.strikePitchDeg},
      {"toeOffPitchDeg", &g.toeOffPitchDeg},
      {"heelLeverM", &g.heelLeverM},
      {"toeLeverM", &g.toeLeverM},
      {"imuHeightM", &g.imuHeightM},
      {"stanceJitterMm", &g.stanceJitterMm},
      {"stanceJitterDeg", &g.stanceJitterDeg},
      {"shockG", &g.shockG},
      {"shockHz", &g.shockHz},
      {"shockDecayMs", &g.shockDecayMs},
      {"shockRateDps", &g.shockRateDps},
      {"climbPerStride", &g.climbPerStride},
      {"runLoadingFraction", &g.runLoadingFraction},
      {"runHeelRiseFraction", &g.runHeelRiseFraction}};
  const std::pair<const char*, bool*> flags[] = {{"running", &g.running}};
  nlohmann::json numbers = j;
  nlohmann::json booleans = nlohmann::json::object();
  if (numbers.contains("running")) {
    booleans["running"] = numbers["running"];
    numbers.erase("running");
  }
  applyFields<std::pair<const char*, double*>>(numbers, path, "gait", fields);
  applyFields<std::pair<const char*, bool*>>(booleans, path, "gait", flags);
  return g;
}

int run(const QStringList& args) {
  QCommandLineParser p;
  const QCommandLineOption route(
      "route", "Named route (paper, square, corridor) or a checkpoint CSV.", "NAME|CSV");
  const QCommandLineOption out("out", "Walk log to write (footnav CSV v1).", "LOG");
  const QCommandLineOption truth("truth", "Ground truth to write.", "TRUTH");
  const QCommandLineOption rate("rate", "Sample rate in Hz.", "HZ", "100");
  const QCommandLineOption seed("seed", "Random seed.", "N", "1");
  const QCommandLineOption still("duration-still", "Seconds standing still at start and end.", "S",
                                 "2");
  const QCommandLineOption noise(
      "noise", "Sensor errors: paper, ideal, consumer, industrial, or a JSON file.", "NAME|JSON",
      "paper");
  const QCommandLineOption floor(
      "floor",
      "Walk a simulated floor plan (office: corridors, rooms, doors; hall: open) instead "
      "of --route; with --plan-out, write the plan.",
      "office|hall");
  const QCommandLineOption floorLength("floor-length", "Route length on the --floor plan, m.", "M",
                                       "640");
  const QCommandLineOption planOut(
      "plan-out", "Write the --floor plan as PNG with its calibration (PLAN.footnav.json).",
      "PLAN.png");
  const QCommandLineOption outliers(
      "outliers", "Faults, e.g. spikes=5,slips=3,lost=10,jitter=200,mag=2,gaps=2 (cli.md).",
      "SPEC");
  const QCommandLineOption gait(
      "gait", "Gait: paper, slow, normal, fast, run, stairs-up, stairs-down, or a JSON file.",
      "NAME|JSON", "paper");
  const QCommandLineOption speed("speed", "A realistic walk at this speed (0.3-2.5 m/s).", "M/S");
  const QCommandLineOption running("running", "Run the middle third of the route.");
  const QCommandLineOption noMag("no-magnetometer", "Simulate a 6-axis IMU.");
  const QCommandLineOption laps(
      "laps", "Walk the route N times (closed routes loop, open ones go back and forth).", "N",
      "1");
  p.addOptions({route, out, truth, rate, seed, still, noise, outliers, gait, speed, running, noMag,
                laps, floor, floorLength, planOut});
  if (auto rc = parseArgs(p, args, "Write a synthetic foot-mounted walk and its ground truth."))
    return *rc;
  const QString cmd = QStringLiteral("simulate");
  if ((!p.isSet(route) && !p.isSet(floor)) || !p.isSet(out) || !p.isSet(truth))
    return usageError(cmd, "--route (or --floor), --out and --truth are required");
  if (p.isSet(route) && p.isSet(floor)) return usageError(cmd, "give --route or --floor, not both");
  if (p.isSet(planOut) && !p.isSet(floor)) return usageError(cmd, "--plan-out needs --floor");
  if (!p.positionalArguments().isEmpty()) return usageError(cmd, "takes no positional arguments");

  sim::SimConfig cfg;
  bool ok = false;
  cfg.rateHz = p.value(rate).toDouble(&ok);
  if (!ok || !(cfg.rateHz >= 10.0 && cfg.rateHz <= 2000.0))
    return usageError(cmd, "--rate takes a number from 10 to 2000");
  if (p.isSet(gait) && p.isSet(speed)) return usageError(cmd, "give --gait or --speed, not both");
  cfg.seed = p.value(seed).toULongLong(&ok);
  if (!ok) return usageError(cmd, "--seed takes a non-negative integer");
  cfg.stillSeconds = p.value(still).toDouble(&ok);
  if (!ok || !(cfg.stillSeconds >= 0.5 && cfg.stillSeconds <= 3600.0))
    return usageError(cmd, "--duration-still takes seconds from 0.5 to 3600");
  cfg.laps = p.value(laps).toInt(&ok);
  if (!ok || cfg.laps < 1 || cfg.laps > 100000)
    return usageError(cmd, "--laps takes a whole number from 1");
  cfg.magnetometer = !p.isSet(noMag);
  try {
    if (p.isSet(outliers)) cfg.faults = sim::FaultConfig::parse(p.value(outliers).toStdString());
  } catch (const std::invalid_argument& e) {
    return usageError(cmd, e.what());
  }
  try {
    const QString n = p.value(noise);
    const std::vector<std::string> noiseNames = sim::NoiseModel::presetNames();
    if (std::find(noiseNames.begin(), noiseNames.end(), n.toStdString()) != noiseNames.end())
      cfg.noise = sim::NoiseModel::preset(n.toStdString());
    else if (QFileInfo(n).isFile())
      cfg.noise = noiseFromJson(n.toStdString());
    else
      (void)sim::NoiseModel::preset(n.toStdString());  // throws with the list of names
    if (p.isSet(speed)) {
      const double v = p.value(speed).toDouble(&ok);
      if (!ok || !(v >= 0.3 && v <= 2.5)) return usageError(cmd, "--speed takes 0.3 to 2.5 m/s");
      cfg.gait = sim::GaitConfig::forSpeed(v);
    } else {
      const std::string g = p.value(gait).toStdString();
      if (QFileInfo(p.value(gait)).isFile())
        cfg.gait = gaitFromJson(g);
      else
        cfg.gait = sim::GaitConfig::preset(g);
    }
    if (p.isSet(running)) cfg.gait.running = true;
    const QString r = p.value(route);
    if (p.isSet(floor)) {
      const double len = p.value(floorLength).toDouble(&ok);
      if (!ok || !(len >= 1.0 && len <= 1e6))
        return usageError(cmd, "--floor-length takes metres from 1 to 1000000");
      const map::SimFloor fl = map::makeFloor(p.value(floor).toStdString(), cfg.seed, len);
      cfg.waypoints = fl.route;
      cfg.route = fl.kind;
      if (p.isSet(planOut)) {
        QString why;
        if (!app::writePlan(map::rasterize(fl), p.value(planOut), &why))
          return inputError(cmd, why.toStdString());
      }
      std::fprintf(stderr,
                   "simulate: %s floor %.1f x %.1f m, route %.1f m, --start %.3f,%.3f,%.2f\n",
                   fl.kind.c_str(), fl.width, fl.height, fl.routeLength(), fl.route.front().x,
                   fl.route.front().y, fl.startYawDeg());
    } else if (QFileInfo(r).isFile()) {
      cfg.waypoints = io::readCheckpoints(r.toStdString());
      cfg.route = QFileInfo(r).completeBaseName().toStdString();
    } else {
      (void)sim::namedRoute(r.toStdString());  // throws with the list of names
      cfg.route = r.toStdString();
    }
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  try {
    const sim::SimResult res = sim::simulate(cfg);
    io::writeLogFile(p.value(out).toStdString(), res.log);
    io::writeTruthFile(p.value(truth).toStdString(), res.truth);
    std::fprintf(stderr, "simulate: %zu samples (%.2f s at %.0f Hz), %zu stance intervals\n",
                 res.log.samples.size(), res.log.samples.empty() ? 0.0 : res.log.samples.back().t,
                 cfg.rateHz, res.stanceIntervals.size());
  } catch (const std::exception& e) {
    return inputError(cmd, e.what());
  }
  return kExitOk;
}

const Registrar kRegistrar("simulate",
                           "Write a synthetic walk (the paper's route by default) and its truth.",
                           run);

}  // namespace
}  // namespace footnav::cli
