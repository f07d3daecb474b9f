#include "app/sources.hpp"

#include "app/link/serial_source.hpp"
#include "app/link/virtual_module.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::app {

sim::SimConfig demoSimConfig(double rateHz) {
  sim::SimConfig cfg;
  cfg.route = "paper";
  cfg.rateHz = rateHz;
  cfg.seed = 1;
  // Back and forth along the open route (an even number of laps) for about 15
  // minutes at 100 Hz before the demo loops, so the module rarely jumps from
  // the route's end to its start. The walk is simulated up front, so at higher
  // rates it gets fewer laps and stays near 90 000 samples: a 1 kHz demo loops
  // after 90 s instead of holding 900 000 samples (~300 MB at its peak).
  const double laps = 40.0 * 100.0 / std::max(rateHz, 1.0);
  cfg.laps = std::clamp(2 * static_cast<int>(std::lround(laps / 2.0)), 2, 40);
  return cfg;
}

SourceFactory defaultSourceFactory() {
  return [](const SourceSpec& spec) -> std::unique_ptr<link::ByteSource> {
    if (spec.kind == SourceSpec::Kind::Serial) {
      link::SerialSettings s;
      s.port = spec.port;
      s.baud = spec.baud;
      return std::make_unique<link::SerialSource>(s);
    }
    link::VirtualModuleConfig cfg;
    cfg.loop = spec.demoLoop;
    cfg.encoding = spec.encoding == io::Encoding::Text || spec.encoding == io::Encoding::XImu3
                       ? spec.encoding
                       : io::Encoding::Binary;
    const sim::SimConfig sim = demoSimConfig(spec.demoRateHz);
    return std::make_unique<link::VirtualModuleSource>(
        link::VirtualModule::simulatedWalk(sim.route, sim.rateHz, sim.seed, sim.laps), cfg,
        spec.demoSpeed);
  };
}

QList<qint32> standardBauds() {
  return {9600, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000};
}

}  // namespace footnav::app
