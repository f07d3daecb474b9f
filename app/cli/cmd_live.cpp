// footnav-cli live: the pipeline as samples arrive from a foot module, and at
// the end what `process` would write and print (cli.md "record and live").
#include "app/cli/common.hpp"
#include "app/cli/metrics_table.hpp"
#include "app/link/capture_run.hpp"
#include "app/run_host.hpp"
#include "nav/config_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace footnav::cli {
namespace {

/// The run host on the stream (app/run_host.hpp): what the window's live walk runs.
class LiveRun {
 public:
  explicit LiveRun(const app::RunSetup& setup)
      : m_run(setup.filters, setup),
        m_host(setup, [this](const std::vector<NavEpoch>& b) { m_run.addAll(b); }) {}

  void add(std::span<const ImuSample> batch, double announcedRateHz) {
    if (!batch.empty()) m_hasMag = m_hasMag || batch.front().hasMag();
    m_host.push(batch, announcedRateHz);
  }
  void finish(double announcedRateHz) {
    m_host.finish(announcedRateHz);
    m_run.close();
  }
  [[nodiscard]] app::RunCollector& collector() { return m_run; }
  [[nodiscard]] const app::RunHost& host() const { return m_host; }

 private:
  app::RunCollector m_run;
  app::RunHost m_host;
  bool m_hasMag = false;
};

int run(const QStringList& args) {
  QCommandLineParser p;
  const link::CaptureCliOptions linkOpts;
  const QCommandLineOption out("out", "Write DIR/track_<filter>.csv and DIR/zupt.csv at the end.",
                               "DIR");
  const QCommandLineOption json("json", "Print the footnav-metrics/1 JSON object at the end.");
  const QCommandLineOption config("config", "Parameters (the JSON the window's settings save).",
                                  "JSON");
  const QCommandLineOption filters("filters", "Filters to run: any of ins,kf,oekf.", "LIST",
                                   "ins,kf,oekf");
  const QCommandLineOption heading("heading", "Starting heading in degrees.", "DEG");
  const QCommandLineOption log("log", "Also record the samples to this walk log.", "LOG");
  linkOpts.addTo(p);
  p.addOptions({out, json, config, filters, heading, log});
  if (auto rc = parseArgs(p, args, "Run INS, KF and OEKF live on a foot module's stream."))
    return *rc;
  const QString cmd = QStringLiteral("live");
  link::CaptureOptions o;
  o.command = cmd;
  if (const QString e = linkOpts.read(p, o); !e.isEmpty()) return usageError(cmd, e);
  if (p.isSet(log)) o.logPath = p.value(log);

  app::RunSetup setup;
  setup.logName = o.port.toStdString();
  if (const QString e = parseFilterList(p.value(filters), setup.filters); !e.isEmpty())
    return usageError(cmd, e);
  if (p.isSet(heading)) {
    if (const QString e = parseHeading(p.value(heading), setup.headingDeg); !e.isEmpty())
      return usageError(cmd, e);
  }
  if (p.isSet(config)) {
    try {
      setup.config = loadConfigFile(p.value(config).toStdString());
      setup.configSource = p.value(config).toStdString();
    } catch (const std::exception& e) {
      return inputError(cmd, e.what());
    }
  }

  LiveRun live(setup);
  const link::CaptureResult r =
      link::runCapture(o, [&](std::span<const ImuSample> batch, const io::StreamDecoder& decoder) {
        live.add(batch, decoder.announcedRateHz());
      });
  live.finish(r.rateHz);
  link::printCaptureSummary(cmd, r);
  app::RunStats stats = live.host().stats();
  std::fprintf(
      stderr,
      "footnav-cli live: the pipeline took %.3f s of CPU-bound work for %.1f s of stream.\n",
      stats.seconds, stats.durationS);
  if (link::captureFailedOnDevice(r) && stats.samples == 0) return kExitDevice;
  if (!live.host().started()) {
    std::fprintf(stderr, "footnav-cli live: no samples arrived; nothing to report.\n");
    return link::captureFailedOnDevice(r) ? kExitDevice : kExitOk;
  }

  stats.log.rows = stats.samples;
  stats.log.lostSamples = r.counters.lostSamples;
  stats.log.clippedSamples = r.counters.clippedSamples;
  nlohmann::json metrics = app::metricsJson(live.collector(), setup, stats);
  metrics["link"] = {{"bytes", r.counters.bytes},
                     {"frames_ok", r.counters.framesOk},
                     {"crc_errors", r.counters.crcErrors},
                     {"bytes_skipped", r.counters.bytesSkipped},
                     {"unknown_frames", r.counters.unknownFrames},
                     {"rejected_samples", r.counters.rejectedSamples},
                     {"lost_samples", r.counters.lostSamples},
                     {"bad_text_lines", r.counters.badTextLines},
                     {"accel_clipped_samples", r.counters.clippedSamples}};
  if (r.xImu3) {  // x-imu3-protocol.md section 6's counters, and what the device said
    const io::ximu3::Counters& x = *r.xImu3;
    nlohmann::json device = nlohmann::json::object();
    for (const auto& [k, v] : r.deviceInfo) device[k] = v;
    nlohmann::json problems = nlohmann::json::array();
    for (const QString& s : r.xImu3Problems) problems.push_back(s.toStdString());
    metrics["link"]["x_imu3"] = {{"frames", x.frames},
                                 {"inertial", x.inertial},
                                 {"magnetometer", x.magnetometer},
                                 {"other_known", x.otherKnown},
                                 {"commands", x.commands},
                                 {"bad_json", x.badJson},
                                 {"unknown_id", x.unknownId},
                                 {"bad_length", x.badLength},
                                 {"bad_escape", x.badEscape},
                                 {"ascii_parse_error", x.asciiParseError},
                                 {"overrun", x.overrun},
                                 {"lost_magnetometer", x.lostMagnetometer},
                                 {"time_discontinuities", x.timeDiscontinuities},
                                 {"clipped_samples", x.clippedSamples},
                                 {"peak_accel_g", x.peakAccG},
                                 {"device", device},
                                 {"problems", problems}};
  }
  if (p.isSet(out)) {
    try {
      app::writeOutputs(p.value(out).toStdString(), live.collector(), setup, stats.headingAligned);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "footnav-cli live: %s\n", e.what());
      return kExitBadInput;
    }
  }
  if (p.isSet(json)) {
    std::printf("%s\n", metrics.dump(2).c_str());
  } else {
    printMetricsTable(metrics);  // what `process` prints (cli.md)
  }
  return link::captureFailedOnDevice(r) ? kExitDevice : kExitOk;
}

const Registrar kRegistrar("live", "Run INS, KF and OEKF live on a foot module's stream.", run);

}  // namespace
}  // namespace footnav::cli
