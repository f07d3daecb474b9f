// Host-to-module commands of FNB1 (serial-protocol.md section 1, "Frame types,
// host to module") and a parser for them, used by the virtual module to answer
// the host the way a real module would.
#pragma once

#include <QByteArray>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace footnav::link {

inline constexpr std::uint8_t kCmdStart = 0x20;  ///< u16 rate in Hz (0 = module default)
inline constexpr std::uint8_t kCmdStop = 0x21;
inline constexpr std::uint8_t kCmdInfo = 0x22;

/// 0x20: start streaming at `rateHz` (0 = the module's default).
[[nodiscard]] QByteArray fnb1StartCommand(std::uint16_t rateHz);
/// 0x21: stop streaming.
[[nodiscard]] QByteArray fnb1StopCommand();
/// 0x22: send the device info frame.
[[nodiscard]] QByteArray fnb1InfoCommand();

struct HostCommand {
  std::uint8_t type = 0;
  std::vector<std::uint8_t> payload;
  /// Rate of a 0x20 command (0 when absent or not a start command).
  [[nodiscard]] std::uint16_t rateHz() const;
};

/// Incremental FNB1 frame parser for the host-to-module direction. Same framing
/// rules as the receiver (sync 0xA5 0x5A, CRC-16/CCITT-FALSE, resync one byte
/// past a bad sync); any type is returned, the caller decides what it knows.
class HostCommandParser {
 public:
  void feed(std::span<const std::uint8_t> bytes, std::vector<HostCommand>& out);
  [[nodiscard]] std::uint64_t crcErrors() const { return m_crcErrors; }
  [[nodiscard]] std::uint64_t bytesSkipped() const { return m_bytesSkipped; }

 private:
  std::vector<std::uint8_t> m_buffer;
  std::uint64_t m_crcErrors = 0;
  std::uint64_t m_bytesSkipped = 0;
};

}  // namespace footnav::link
