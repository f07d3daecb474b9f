// Foot-module wire formats (spec: serial-protocol.md): FNB1 binary frames and
// text lines, and the x-IMU3 stream (nav/io/ximu3.hpp, x-imu3-protocol.md),
// with the automatic choice between them. Pure functions of bytes
// to samples plus counters; no Qt, no I/O, so they fuzz and test in isolation.
#pragma once

#include "nav/io/ximu3.hpp"
#include "nav/types.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace footnav::io {

/// Binary and Text are FNB1's two forms; XImu3 is the x-io x-IMU3's stream
/// (its ASCII and binary messages, mixed frame by frame).
enum class Encoding { Auto, Binary, Text, XImu3 };
[[nodiscard]] std::string toString(Encoding e);  // "auto"|"binary"|"text"|"x-imu3"
[[nodiscard]] Encoding encodingFromString(const std::string& s);

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF). crc16("123456789") == 0x29B1.
[[nodiscard]] std::uint16_t crc16CcittFalse(std::span<const std::uint8_t> bytes);

/// Counters every receiver keeps (names as hostile.json where they overlap).
/// In text mode bytesSkipped and bytesOutsideGoodFrames count the bytes of
/// lines that did not parse (with their line ends); while still hunting, the
/// binary view of the bytes is reported, with the text line counts.
struct DecoderCounters {
  std::uint64_t bytes = 0;                   ///< bytes fed
  std::uint64_t framesOk = 0;                ///< frames whose CRC checks, any type
  std::uint64_t crcErrors = 0;               ///< candidate frames whose CRC failed
  std::uint64_t bytesSkipped = 0;            ///< bytes skipped while hunting for sync
  std::uint64_t bytesOutsideGoodFrames = 0;  ///< stream bytes in no good frame
  std::uint64_t unknownFrames = 0;           ///< good frames of unknown type
  std::uint64_t samples = 0;                 ///< samples delivered
  std::uint64_t rejectedSamples = 0;         ///< NaN/inf/implausible samples dropped
  std::uint64_t lostSamples = 0;             ///< gaps in seq (binary) or in t (text)
  std::uint64_t textLines = 0;               ///< text lines that parsed as samples
  std::uint64_t badTextLines = 0;            ///< text lines that did not parse
  std::uint64_t statusFrames = 0;            ///< 0x11 status frames
  std::uint64_t moduleFaults = 0;            ///< status frames with the sensor-fault bit
  std::uint64_t moduleOverruns = 0;          ///< status frames with the buffer-overrun bit
  // Added by nav/io (not in hostile.json):
  std::uint64_t badLengthFrames = 0;   ///< good-CRC frames of a known type but wrong len
  std::uint64_t duplicateSamples = 0;  ///< sample frames repeating the previous seq (dropped)
  std::uint64_t seqResets = 0;         ///< seq jumped backwards (module restart): clock re-anchored
  std::uint64_t nonIncreasingTime = 0;  ///< samples whose clock did not advance (dropped)
  std::uint64_t clippedSamples = 0;     ///< x-IMU3: accelerometer at its range (ximu3::Counters)
};

/// Latest 0x11 status.
struct ModuleStatus {
  std::uint16_t flags = 0;
  std::uint16_t supplyMv = 0;
};

/// Incremental decoder. Feed bytes in any chunking; the result is identical.
/// Sample `t` is the unwrapped module clock in seconds minus that of the first
/// sample kept (so the first sample has t = 0), as in the conformance vectors.
class StreamDecoder {
 public:
  explicit StreamDecoder(Encoding forced = Encoding::Auto, const ximu3::DecoderOptions& xImu3 = {});

  /// Decodes `bytes`, appending complete samples to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<ImuSample>& out);
  /// End of stream: a final unterminated text line is parsed if complete.
  void finish(std::vector<ImuSample>& out);

  [[nodiscard]] Encoding encoding() const;  ///< Auto while still hunting
  /// The shared counters. x-IMU3 in FNB1 terms: frames_ok = good frames,
  /// unknown_frames = unknown_id, bad_length_frames = bad_length, bad_text_lines
  /// = ascii_parse_error + bad_json, crc_errors = bad_escape + overrun,
  /// bytes_skipped = the damaged frames' bytes; all of them in xImu3()->counters().
  [[nodiscard]] const DecoderCounters& counters() const;
  /// The x-IMU3 decoder once the stream is x-IMU3 (its counters, responses,
  /// device info); nullptr otherwise.
  [[nodiscard]] const ximu3::Decoder* xImu3() const;
  [[nodiscard]] ximu3::Decoder* xImu3();
  /// Device info key=value pairs (0x10 frames; `#` metadata lines in text).
  [[nodiscard]] const Metadata& deviceInfo() const;
  [[nodiscard]] std::optional<ModuleStatus> status() const;
  /// Text mode: rate from `# rate_hz:`; binary: from device info `rate_hz`;
  /// x-IMU3: 400 Hz / divisor read off the timestamps; 0 if unknown.
  [[nodiscard]] double announcedRateHz() const;

 private:
  struct Impl;
  std::shared_ptr<Impl> m_impl;  // shared_ptr keeps the header light; not shared in practice
};

/// FNB1 encoders for the virtual module and tests.
[[nodiscard]] std::vector<std::uint8_t> encodeFrame(std::uint8_t type,
                                                    std::span<const std::uint8_t> payload);
/// Type 0x01 (with magnetometer) when sample.hasMag(), else 0x02.
[[nodiscard]] std::vector<std::uint8_t> encodeSampleFrame(std::uint32_t seq, std::uint32_t tUs,
                                                          const ImuSample& s);
[[nodiscard]] std::vector<std::uint8_t> encodeInfoFrame(const Metadata& info);
[[nodiscard]] std::vector<std::uint8_t> encodeStatusFrame(const ModuleStatus& st);
/// Host-to-module commands (optional for modules): 0x20 start at `rateHz`
/// (0 = module default), 0x21 stop, 0x22 send device info.
[[nodiscard]] std::vector<std::uint8_t> encodeStartCommand(std::uint16_t rateHz);
[[nodiscard]] std::vector<std::uint8_t> encodeStopCommand();
[[nodiscard]] std::vector<std::uint8_t> encodeInfoRequest();
/// One text line `t,ax,ay,az,gx,gy,gz[,mx,my,mz]\n`.
[[nodiscard]] std::string encodeTextLine(const ImuSample& s);

}  // namespace footnav::io
