// OpenShoe / oblu / Osmium protocol family (issue 4): what the firmware of
// hcarlsso/openshoe-framework sends and accepts, as read from its sources
// (src/external_interfaces/external_interface.c, parsing_util.h,
// response_functions.c; src/tables/control_tables.h, system_states.c) and
// from GT Silicon's host apps (inertialelements/OpenDaRe
// BluetoothChatFragment.java, iOpenDaReX MainViewController.swift).
//
// Module to host
//   Data package:   0xAA | pkg# MSB | pkg# LSB | N | payload (N bytes) | sum MSB | sum LSB
//     sum = 16-bit sum of every byte from 0xAA through the last payload byte
//     (calc_checksum in parsing_util.h). pkg# increments once per package and
//     wraps at 2^16. The payload is the raw memory of every enabled state in
//     ascending state-ID order; the AVR32 is big-endian, so integers and
//     IEEE-754 floats are big-endian on the wire.
//   Acknowledgement of a host command: 0xA0 | command header | sum MSB | sum LSB
//     with sum = 0xA0 + header (send_ak in external_interface.c).
// Host to module
//   Command:        header | arguments | sum MSB | sum LSB, sum over header and
//     arguments (has_valid_checksum). IDs from control_tables.h: 0x01 ACK
//     (2-byte package number), 0x22 all output off, 0x32 all processing off,
//     0x34 step-wise dead reckoning, 0x40 "normal IMU" (1 mode byte).
//   Mode byte: low nibble d = log2 output divider + 1 (1 = every IMU tick,
//     0 = off), 0x10 = lossless (the module resends the oldest package until
//     the host ACKs its number; response_functions.c set_lossless_trans),
//     0x20 = output once (pull).
// Outputs decoded here
//   Raw IMU (normal_imu): IMU_TS_SID 0x01 (u32 ts, the AVR32 COUNT cycle
//     counter) then U_K_SID 0x13 (6 x f32: specific force x,y,z in m/s^2,
//     angular rate x,y,z in rad/s): N = 28.
//   Step-wise dead reckoning (stepwise_dead_reckoning, lossless): DX_SID 0x30
//     (4 x f32: dx, dy, dz in m, dtheta in rad, since the last filter reset),
//     DP_SID 0x31 (10 x f32: their 4x4 covariance, upper triangle row by row:
//     xx xy xz xth yy yz yth zz zth thth, nav_eq.c stepwise_system_reset), then
//     STEP_COUNTER_SID 0x32 (u16): N = 58, 64 bytes a package.
// The host ACKs every good package in lossless mode (takePendingAcks), and
// drops repeats of the package it accepted last (retransmissions).
#pragma once

#include "nav/types.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace footnav::io::openshoe {

inline constexpr std::uint8_t kPackageHeader = 0xAA;  ///< STATE_OUTPUT_HEADER
inline constexpr std::uint8_t kAckHeader = 0xA0;      ///< module's acknowledgement
inline constexpr std::uint8_t kCmdAck = 0x01;
inline constexpr std::uint8_t kCmdPing = 0x03;
inline constexpr std::uint8_t kCmdOutputAllOff = 0x22;
inline constexpr std::uint8_t kCmdAllProcessingOff = 0x32;
inline constexpr std::uint8_t kCmdStepwiseDeadReckoning = 0x34;
inline constexpr std::uint8_t kCmdNormalImu = 0x40;
inline constexpr std::uint8_t kModeLossless = 0x10;
inline constexpr std::size_t kRawImuPayload = 28;    ///< u32 ts + 6 x f32
inline constexpr std::size_t kStepwisePayload = 58;  ///< 4 + 10 x f32 + u16

/// 16-bit sum of the bytes (calc_checksum of parsing_util.h).
[[nodiscard]] std::uint16_t checksum16(std::span<const std::uint8_t> bytes);

/// One step-wise dead-reckoning package: displacement and heading change since
/// the previous filter reset, in the frame of the foot at that reset.
struct StepDisplacement {
  std::uint16_t packageNumber = 0;
  double dx = 0.0, dy = 0.0, dz = 0.0;  ///< m
  double dtheta = 0.0;                  ///< rad
  std::array<double, 10> covariance{};  ///< packed upper triangle (see above)
  std::uint16_t stepCounter = 0;

  /// The packed covariance as a symmetric 4x4 matrix over (dx, dy, dz, dtheta).
  [[nodiscard]] Eigen::Matrix4d covarianceMatrix() const;
};

enum class PayloadLayout {
  Auto,        ///< by payload size: 28 raw IMU, 58 step-wise dead reckoning
  RawImu,      ///< every package is raw IMU output
  StepwiseDr,  ///< every package is step-wise dead-reckoning output
};

struct DecoderOptions {
  PayloadLayout layout = PayloadLayout::Auto;
  /// Rate of the ts counter: the AVR32 COUNT register runs at the CPU clock.
  /// 64 MHz is an assumption for the MIMU22BT boards; set it for your board.
  double timestampHz = 64.0e6;
  /// Per-axis signs applied to acc and gyr (the module's IMU frame as it is by
  /// default; e.g. (1, -1, -1) turns a z-down frame into footnav's z up).
  Vec3 axisSigns = Vec3::Ones();
};

struct DecoderCounters {
  std::uint64_t bytes = 0;              ///< bytes fed
  std::uint64_t packages = 0;           ///< 0xAA packages whose checksum holds
  std::uint64_t checksumErrors = 0;     ///< candidate packages whose checksum failed
  std::uint64_t bytesSkipped = 0;       ///< bytes in no good package or acknowledgement
  std::uint64_t acks = 0;               ///< 0xA0 acknowledgements of host commands
  std::uint64_t duplicatePackages = 0;  ///< repeats of the last accepted package number
  std::uint64_t lostPackages = 0;       ///< gaps in the package number
  std::uint64_t unknownPayloads = 0;    ///< good packages of a size no layout fits
  std::uint64_t samples = 0;            ///< raw IMU samples delivered
  std::uint64_t rejectedSamples = 0;    ///< NaN/inf/implausible samples dropped
  std::uint64_t steps = 0;              ///< step-wise packages delivered
  std::uint64_t rejectedSteps = 0;      ///< step-wise packages with NaN/inf values
};

/// Incremental decoder of the module-to-host stream; any chunking gives the
/// same result. Sample t is the unwrapped ts clock in seconds minus that of
/// the first sample kept; seq is the unwrapped package number.
class Decoder {
 public:
  explicit Decoder(DecoderOptions opts = {});

  void feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& samples,
            std::vector<StepDisplacement>& steps);
  /// End of stream: a trailing incomplete package is counted as skipped.
  void finish();

  [[nodiscard]] const DecoderCounters& counters() const { return m_counters; }
  /// Package numbers to acknowledge (ackCommand) in lossless mode, in arrival
  /// order, including retransmissions; the list is emptied.
  [[nodiscard]] std::vector<std::uint16_t> takePendingAcks();
  /// Command headers the module acknowledged (0xA0 packets), in order.
  [[nodiscard]] const std::vector<std::uint8_t>& acknowledgedCommands() const {
    return m_ackedCommands;
  }

 private:
  bool parseOne();
  void package(const std::uint8_t* p, std::size_t n);
  void rawImu(std::uint16_t number, const std::uint8_t* p);
  void stepwise(std::uint16_t number, const std::uint8_t* p);
  [[nodiscard]] bool acceptNumber(std::uint16_t number);
  void skip(std::size_t n);

  DecoderOptions m_opts;
  DecoderCounters m_counters;
  std::vector<std::uint8_t> m_buf;
  std::size_t m_pos = 0;
  std::vector<std::uint16_t> m_pendingAcks;
  std::vector<std::uint8_t> m_ackedCommands;
  std::vector<ImuSample>* m_samples = nullptr;
  std::vector<StepDisplacement>* m_steps = nullptr;
  bool m_haveNumber = false;
  std::uint16_t m_lastNumber = 0;
  std::uint64_t m_number64 = 0;
  bool m_haveTs = false;
  std::uint32_t m_lastTs = 0;
  std::uint64_t m_ts64 = 0;
  bool m_haveOrigin = false;
  std::uint64_t m_origin = 0;
};

// ------------------------------------------------------ host command builders

/// header | args | sum MSB | sum LSB.
[[nodiscard]] std::vector<std::uint8_t> buildCommand(std::uint8_t header,
                                                     std::span<const std::uint8_t> args = {});
/// 0x40 normal IMU: raw IMU output every 2^(log2Divider-1) ticks (log2Divider 1..15).
[[nodiscard]] std::vector<std::uint8_t> startRawImuCommand(std::uint8_t log2Divider = 1,
                                                           bool lossless = false);
/// 0x34: initial alignment, then step-wise dead-reckoning output (always lossless).
[[nodiscard]] std::vector<std::uint8_t> startStepwiseDrCommand();
/// Stops step-wise output as GT Silicon's apps do: 0x32 all processing off,
/// then 0x22 all output off (two commands, concatenated).
[[nodiscard]] std::vector<std::uint8_t> stopStepwiseDrCommand();
[[nodiscard]] std::vector<std::uint8_t> stopOutputCommand();  ///< 0x22 only
/// 0x01 | pkg# MSB | pkg# LSB | sum MSB | sum LSB.
[[nodiscard]] std::vector<std::uint8_t> ackCommand(std::uint16_t packageNumber);

// -------------------------------------- module-side builders (virtual module)

/// 0xAA package exactly as assemble_output_data builds it.
[[nodiscard]] std::vector<std::uint8_t> buildPackage(std::uint16_t number,
                                                     std::span<const std::uint8_t> payload);
/// 0xA0 acknowledgement exactly as send_ak builds it.
[[nodiscard]] std::vector<std::uint8_t> buildModuleAck(std::uint8_t commandHeader);
[[nodiscard]] std::vector<std::uint8_t> rawImuPayload(std::uint32_t ts, const ImuSample& s);
[[nodiscard]] std::vector<std::uint8_t> stepwisePayload(const StepDisplacement& step);

}  // namespace footnav::io::openshoe
