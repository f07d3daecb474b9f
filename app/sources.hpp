// Which live source the worker opens, and the glue that makes it: the serial
// port (or pseudo-terminal) and the built-in virtual foot module of the demo
// (app/link). The port list is an injectable function so tests run without
// hardware (as QGroundControl's SerialPortManager).
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/link_options.hpp"
#include "app/link/serial_source.hpp"
#include "nav/io/stream_decoder.hpp"
#include "nav/map/floor_gen.hpp"
#include "nav/sim/simulator.hpp"

#include <QList>
#include <QString>

#include <functional>
#include <memory>

namespace footnav::app {

/// The source, and how to read and talk to it: the protocol (FNB1 automatic,
/// x-IMU3 forced, OpenShoe), OpenShoe's lossless mode, the start and info
/// commands on connect and the x-IMU3 settings, as footnav-cli record / live
/// take them (link::LinkOptions).
struct SourceSpec : link::LinkOptions {
  enum class Kind { Demo, Serial };
  Kind kind = Kind::Demo;
  QString port;  ///< device path or port name (Serial)
  qint32 baud = 921600;
  /// Demo: XImu3 (or the x-IMU3 protocol) makes it an x-IMU3; it speaks no OpenShoe.
  io::Encoding encoding = io::Encoding::Auto;
  double demoRateHz = 100.0;  ///< virtual module's rate (Demo)
  bool demoLoop = true;       ///< walk the route again and again (Demo)
  double demoSpeed = 1.0;     ///< real time = 1 (Demo)
};

/// The demo's floor (issue 14): a simulated office (nav/map/floor_gen, seed 1,
/// as `footnav-cli simulate --floor office`) whose route the virtual module
/// walks, about 13 minutes at 100 Hz (shorter at higher rates, so the
/// simulated walk stays near 80 000 samples).
[[nodiscard]] map::SimFloor demoFloor(double rateHz);
/// The simulator configuration of the demo: demoFloor's route at `rateHz`,
/// with a consumer gyro and no magnetometer (map::floorWalk), so the heading
/// drifts and the map estimator has something to hold.
[[nodiscard]] sim::SimConfig demoSimConfig(double rateHz);

/// Makes the byte source for a spec (in the calling thread).
using SourceFactory = std::function<std::unique_ptr<link::ByteSource>(const SourceSpec&)>;
[[nodiscard]] SourceFactory defaultSourceFactory();

/// The serial ports now present (link::systemPorts, described by USB identity).
using PortEnumerator = link::PortEnumerator;

/// Standard baud rates offered in the toolbar (serial-protocol.md: 115200 text, 921600 binary).
[[nodiscard]] QList<qint32> standardBauds();

}  // namespace footnav::app
