#include "app/sources.hpp"

#include "app/link/serial_source.hpp"
#include "app/link/virtual_module.hpp"
#include "nav/map/scenario.hpp"

#include <algorithm>
#include <cmath>

namespace footnav::app {

map::SimFloor demoFloor(double rateHz) {
  // 1000 m at 100 Hz; the walk is simulated up front, so higher rates get a
  // shorter route (a 1 kHz demo loops after about 80 s instead of holding
  // 800 000 samples).
  const double metres = std::clamp(1000.0 * 100.0 / std::max(rateHz, 1.0), 100.0, 1000.0);
  return map::makeFloor("office", 1, metres);
}

sim::SimConfig demoSimConfig(double rateHz) { return map::floorWalk(demoFloor(rateHz), 1, rateHz); }

SourceFactory defaultSourceFactory() {
  return [](const SourceSpec& spec) -> std::unique_ptr<link::ByteSource> {
    if (spec.kind == SourceSpec::Kind::Serial) {
      return std::make_unique<link::SerialSource>(link::serialSettings(spec.port, spec.baud, spec));
    }
    link::VirtualModuleConfig cfg;
    cfg.sourceName = "floor:office";
    cfg.loop = spec.demoLoop;
    // The x-IMU3 protocol or encoding makes the demo an x-IMU3; text stays text.
    if (spec.protocol == link::LinkProtocol::XImu3 || spec.encoding == io::Encoding::XImu3) {
      cfg.encoding = io::Encoding::XImu3;
    } else {
      cfg.encoding =
          spec.encoding == io::Encoding::Text ? io::Encoding::Text : io::Encoding::Binary;
    }
    return std::make_unique<link::VirtualModuleSource>(
        sim::simulate(demoSimConfig(spec.demoRateHz)).log, cfg, spec.demoSpeed);
  };
}

QList<qint32> standardBauds() {
  return {9600, 57600, 115200, 230400, 460800, 921600, 1000000, 2000000};
}

}  // namespace footnav::app
