// How the host reads a module and what it says to it, the same for
// `footnav-cli record` / `live` (CaptureOptions, their --protocol, --lossless,
// --start-rate, --request-info and --ximu3-* options) and the window
// (SourceSpec, the connection bar's choice): SerialSource sends the start and
// info commands of `protocol` on every connect (serialSettings), LinkSession
// decodes the protocol and talks to an x-IMU3 (LinkSession::configure).
#pragma once

#include "app/link/byte_source.hpp"
#include "app/link/ximu3_host.hpp"

#include <cstdint>
#include <optional>

namespace footnav::link {

struct LinkOptions {
  LinkProtocol protocol = LinkProtocol::Fnb1;
  bool openShoeLossless = false;  ///< OpenShoe: the host ACKs every package
  /// Start command on connect (stop at the end): FNB1 0x20 at this rate (0 =
  /// the module's default); OpenShoe 0x40, raw IMU output at every IMU tick.
  std::optional<std::uint16_t> startRateHz;
  bool requestInfo = false;  ///< FNB1 0x22 (device info) on connect
  XImu3Settings xImu3;       ///< what to set on an x-IMU3 (found by the stream or forced)
};

}  // namespace footnav::link
