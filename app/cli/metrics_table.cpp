// The text report of `process` (and, as cli.md asks, of `live`).
#include "app/cli/metrics_table.hpp"

#include <cstdio>

namespace footnav::cli {

void printMetricsTable(const nlohmann::json& m) {
  const auto& log = m["log"];
  std::printf("log: %lld samples, %.2f s at %.1f Hz, %lld lost, %lld rows skipped\n",
              log["samples"].get<long long>(), log["duration_s"].get<double>(),
              log["rate_hz"].get<double>(), log["lost_samples"].get<long long>(),
              log["skipped_rows"].get<long long>());
  if (log.value("accel_clipped_samples", 0LL) > 0) {
    std::printf(
        "log: %lld samples with the accelerometer at its range (clipped impacts: expect "
        "drift)\n",
        log["accel_clipped_samples"].get<long long>());
  }
  std::printf(
      "zupt: %lld stationary intervals, %.1f %% of samples stationary, longest without "
      "stance %.2f s, watchdog acted %lld times\n",
      m["zupt"]["intervals"].get<long long>(),
      100.0 * m["zupt"]["stationary_fraction"].get<double>(),
      m["zupt"]["longest_without_stance_s"].get<double>(),
      m["zupt"]["watchdog_actions"].get<long long>());
  if (log["gaps"].get<long long>() > 0) {
    std::printf(
        "gaps: %lld in the data (%.2f s, longest %.2f s), never integrated: held %.2f s "
        "until the next stance\n",
        log["gaps"].get<long long>(), log["gap_s"].get<double>(),
        log["longest_gap_s"].get<double>(), log["held_s"].get<double>());
  }
  std::printf("heading: %.2f deg from %s\n\n", m["alignment"]["heading_deg"].get<double>(),
              m["alignment"]["heading_source"].get<std::string>().c_str());
  bool table = false;  // the Table 4 header only above rows that fill it
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    table = table || (m["filters"].contains(name) && m["filters"][name].contains("error") &&
                      m["filters"][name]["error"].contains("east"));
  }
  if (table) {
    std::printf("%-5s %10s %10s %10s %10s %10s %10s %9s %9s %9s\n", "", "E min", "E max", "E RMSE",
                "N min", "N max", "N RMSE", "2D RMSE", "final", "dist");
  }
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    if (!m["filters"].contains(name)) continue;
    const auto& f = m["filters"][name];
    if (f.contains("error") && f["error"].contains("east")) {
      const auto& e = f["error"];
      std::printf("%-5s %10.4f %10.4f %10.4f %10.4f %10.4f %10.4f %9.4f %9.4f %9.2f\n", name,
                  e["east"]["min_m"].get<double>(), e["east"]["max_m"].get<double>(),
                  e["east"]["rmse_m"].get<double>(), e["north"]["min_m"].get<double>(),
                  e["north"]["max_m"].get<double>(), e["north"]["rmse_m"].get<double>(),
                  e["rmse_2d_m"].get<double>(), e["final_m"].get<double>(),
                  f["distance_m"].get<double>());
    } else if (f.contains("error")) {
      std::printf("%-5s final error %.4f m (%.2f %% of %.2f m)\n", name,
                  f["error"]["final_m"].get<double>(),
                  f["error"]["final_pct_distance"].get<double>(), f["distance_m"].get<double>());
    } else {
      const auto& p = f["final"];
      std::printf("%-5s final position (%.3f, %.3f, %.3f) m after %.2f m\n", name,
                  p[0].get<double>(), p[1].get<double>(), p[2].get<double>(),
                  f["distance_m"].get<double>());
    }
  }
  bool residual = false;
  for (const char* name : {"ins", "kf", "oekf", "map"}) {
    if (!m["filters"].contains(name) || !m["filters"][name].contains("error") ||
        !m["filters"][name]["error"].contains("east"))
      continue;
    if (!residual) {
      std::printf("\n%-5s %14s %14s %14s %14s\n", "", "E residual %", "E confidence %",
                  "N residual %", "N confidence %");
      residual = true;
    }
    const auto& e = m["filters"][name]["error"];
    std::printf(
        "%-5s %14.4f %14.4f %14.4f %14.4f\n", name, e["east"]["residual_rate_pct"].get<double>(),
        e["east"]["confidence_pct"].get<double>(), e["north"]["residual_rate_pct"].get<double>(),
        e["north"]["confidence_pct"].get<double>());
  }
  if (m["filters"].contains("map")) {
    const auto& f = m["filters"]["map"];
    std::printf("\nmap: %lld particles, %lld strides, %lld resamplings, %lld re-initialisations\n",
                f["particles"].get<long long>(), f["strides"].get<long long>(),
                f["resamplings"].get<long long>(), f["reinitialisations"].get<long long>());
  }
  std::printf("\nprocessed in %.3f s\n", m["processing"]["seconds"].get<double>());
}

}  // namespace footnav::cli
