#include "app/sources.hpp"

#include "app/link/serial_source.hpp"
#include "app/link/virtual_module.hpp"

namespace footnav::app {

sim::SimConfig demoSimConfig(double rateHz) {
  sim::SimConfig cfg;
  cfg.route = "paper";
  cfg.rateHz = rateHz;
  cfg.seed = 1;
  // Back and forth along the open route for about 15 minutes before the demo
  // loops, so the module never jumps from the route's end to its start.
  cfg.laps = 40;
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
    cfg.encoding = spec.encoding == io::Encoding::Text ? io::Encoding::Text : io::Encoding::Binary;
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
