#include "app/link/host_commands.hpp"

#include "nav/io/stream_decoder.hpp"

#include <array>

namespace footnav::link {
namespace {

QByteArray toQByteArray(const std::vector<std::uint8_t>& v) {
  return QByteArray(reinterpret_cast<const char*>(v.data()), static_cast<qsizetype>(v.size()));
}

constexpr std::uint8_t kSync0 = 0xA5;
constexpr std::uint8_t kSync1 = 0x5A;
constexpr std::size_t kHeader = 4;  // sync, sync, type, len
constexpr std::size_t kCrc = 2;

}  // namespace

QByteArray fnb1StartCommand(std::uint16_t rateHz) {
  const std::array<std::uint8_t, 2> payload{static_cast<std::uint8_t>(rateHz & 0xFF),
                                            static_cast<std::uint8_t>(rateHz >> 8)};
  return toQByteArray(io::encodeFrame(kCmdStart, payload));
}

QByteArray fnb1StopCommand() { return toQByteArray(io::encodeFrame(kCmdStop, {})); }

QByteArray fnb1InfoCommand() { return toQByteArray(io::encodeFrame(kCmdInfo, {})); }

std::uint16_t HostCommand::rateHz() const {
  if (type != kCmdStart || payload.size() < 2) return 0;
  return static_cast<std::uint16_t>(payload[0] | (payload[1] << 8));
}

void HostCommandParser::feed(std::span<const std::uint8_t> bytes, std::vector<HostCommand>& out) {
  m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
  std::size_t pos = 0;
  while (m_buffer.size() - pos >= kHeader) {
    if (m_buffer[pos] != kSync0 || m_buffer[pos + 1] != kSync1) {
      ++pos;
      ++m_bytesSkipped;
      continue;
    }
    const std::size_t len = m_buffer[pos + 3];
    const std::size_t total = kHeader + len + kCrc;
    if (m_buffer.size() - pos < total) break;  // wait for the rest of the frame
    const auto body = std::span<const std::uint8_t>(m_buffer).subspan(pos + 2, 2 + len);
    const std::uint16_t crc = static_cast<std::uint16_t>(m_buffer[pos + kHeader + len] |
                                                         (m_buffer[pos + kHeader + len + 1] << 8));
    if (io::crc16CcittFalse(body) != crc) {
      ++m_crcErrors;
      ++pos;  // serial-protocol.md: skip one byte past the sync and hunt again
      ++m_bytesSkipped;
      continue;
    }
    HostCommand cmd;
    cmd.type = m_buffer[pos + 2];
    cmd.payload.assign(body.begin() + 2, body.end());
    out.push_back(std::move(cmd));
    pos += total;
  }
  m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(pos));
}

}  // namespace footnav::link
