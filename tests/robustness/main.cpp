// footnav_robustness: the robustness suite's command (docs/robustness.md).
#include "nav/config_json.hpp"
#include "nav/io/log_io.hpp"
#include "suite.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace {

using namespace footnav;

const char* kUsage =
    "usage: footnav_robustness [--config FILE] [--split all|tune|report] [--walks N]\n"
    "                          [--threads N] [--only FACTOR=LEVEL]... [--md FILE]\n"
    "                          [--csv FILE] [--json FILE] [--title TEXT]\n"
    "       footnav_robustness --dump SEED DIR [--walks N]\n"
    "Monte Carlo over gait x IMU grade x rate x faults of simulated walks through\n"
    "nav::Pipeline with the parameters of --config (the file footnav-cli --config\n"
    "reads; default: the built-in defaults). Seeds 1..N (default 480); the tune\n"
    "half is the even seeds, the report half the odd ones. Prints a Markdown table\n"
    "per class (median / p95 / worst) on stdout unless --md is given.\n"
    "--dump writes walk SEED of the design as DIR/walk.csv and DIR/truth.csv.\n";

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "footnav_robustness: %s\n%s", why.c_str(), kUsage);
  std::exit(2);
}

int toInt(const std::string& opt, const std::string& v, int lo, int hi) {
  try {
    std::size_t used = 0;
    const int n = std::stoi(v, &used);
    if (used == v.size() && n >= lo && n <= hi) return n;
  } catch (const std::exception&) {
  }
  usage(opt + " takes a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    std::fprintf(stderr, "footnav_robustness: cannot write %s\n", path.c_str());
    std::exit(3);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string configPath;
  std::string split = "all";
  int walks = 480;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::pair<std::string, std::string>> only;
  std::string mdPath;
  std::string csvPath;
  std::string jsonPath;
  std::string title;
  int dumpSeed = 0;
  std::string dumpDir;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--config") {
      configPath = value();
    } else if (a == "--split") {
      split = value();
      if (split != "all" && split != "tune" && split != "report")
        usage("--split takes all, tune or report");
    } else if (a == "--walks") {
      walks = toInt(a, value(), 1, 100000);
    } else if (a == "--threads") {
      threads = toInt(a, value(), 1, 256);
    } else if (a == "--only") {
      const std::string v = value();
      const std::size_t eq = v.find('=');
      if (eq == std::string::npos) usage("--only takes FACTOR=LEVEL, e.g. fault=gaps");
      only.emplace_back(v.substr(0, eq), v.substr(eq + 1));
      bool ok = false;
      for (const robustness::Factor& f : robustness::factors()) {
        if (f.name != only.back().first) continue;
        for (const std::string& l : f.levels) ok = ok || l == only.back().second;
      }
      if (!ok) usage("--only: unknown class " + v);
    } else if (a == "--md") {
      mdPath = value();
    } else if (a == "--csv") {
      csvPath = value();
    } else if (a == "--json") {
      jsonPath = value();
    } else if (a == "--title") {
      title = value();
    } else if (a == "--dump") {
      dumpSeed = toInt(a, value(), 1, 100000);
      dumpDir = value();
    } else {
      usage("unknown argument " + a);
    }
  }

  PipelineConfig cfg;
  try {
    if (!configPath.empty()) cfg = loadConfigFile(configPath);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footnav_robustness: %s\n", e.what());
    return 3;
  }

  std::vector<robustness::WalkSpec> design = robustness::design(std::max(walks, dumpSeed));
  if (dumpSeed > 0) {
    const robustness::WalkSpec& w = design[static_cast<std::size_t>(dumpSeed - 1)];
    sim::SimConfig sc = w.sim;
    const sim::SimResult r = sim::simulate(sc);
    try {
      std::filesystem::create_directories(dumpDir);
      io::writeLogFile(dumpDir + "/walk.csv", r.log);
      io::writeTruthFile(dumpDir + "/truth.csv", r.truth);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "footnav_robustness: --dump: %s\n", e.what());
      return 3;
    }
    std::fprintf(stderr, "walk %d: %s %s %s Hz %s (faults %s), %zu rows, %.1f s\n", w.seed,
                 w.gait.c_str(), w.imu.c_str(), w.rate.c_str(), w.fault.c_str(),
                 sc.faults.toString().c_str(), r.log.samples.size(),
                 r.truth.back().t - r.truth.front().t);
    return 0;
  }

  std::vector<robustness::WalkSpec> chosen;
  for (robustness::WalkSpec& w : design) {
    if (split == "tune" && !w.tuneHalf()) continue;
    if (split == "report" && w.tuneHalf()) continue;
    bool keep = true;
    for (const auto& [f, l] : only) keep = keep && w.level(f) == l;
    if (keep) chosen.push_back(std::move(w));
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<robustness::WalkResult> results = robustness::runAll(chosen, cfg, threads);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t samples = 0;
  for (const auto& r : results) samples += r.samples;
  std::fprintf(stderr, "footnav_robustness: %zu walks, %zu samples in %.1f s on %d threads\n",
               results.size(), samples, secs, threads);

  if (title.empty()) {
    title = "Robustness suite, " + (split == "all" ? std::string("both halves") : split + " half") +
            ", " + std::to_string(results.size()) + " walks, config " +
            (configPath.empty() ? std::string("defaults") : configPath);
  }
  const std::string md = robustness::markdown(results, title);
  if (mdPath.empty()) {
    std::fputs(md.c_str(), stdout);
  } else {
    writeFile(mdPath, md);
  }
  if (!csvPath.empty()) writeFile(csvPath, robustness::csv(results));
  if (!jsonPath.empty()) writeFile(jsonPath, robustness::json(results, title));
  return 0;
}
