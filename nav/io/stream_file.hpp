// Byte streams read as walk logs (issue 13, "every stream the link speaks
// opens as a file"): what a serial terminal captures from a foot module is
// a file like any log. The kind is told by content, never by the extension,
// with the receivers' own rules (serial-protocol.md 3: two good frames select
// binary, two parsing lines select text; OpenShoe packages by their 16-bit
// sums); the samples are what the live link would have decoded, byte for byte.
#pragma once

#include "nav/io/log_io.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace footnav::io {

enum class StreamKind {
  None,
  Fnb1,      ///< serial-protocol.md 1: 0xA5 0x5A frames with CRC-16
  Text,      ///< serial-protocol.md 2: one CSV sample a line, `#` metadata
  OpenShoe,  ///< OpenShoe / oblu 0xAA packages (nav/io/openshoe.hpp)
};

/// "FNB1 byte stream", "text-protocol capture", "OpenShoe byte stream".
[[nodiscard]] std::string describe(StreamKind k);

/// The binary stream the first bytes hold (FNB1 or OpenShoe), or None. A text
/// file never passes: both need framing with valid check sums.
[[nodiscard]] StreamKind sniffBinaryStream(std::span<const std::uint8_t> bytes);

/// True when the text decoder of serial-protocol.md 2 accepts the first lines.
[[nodiscard]] bool looksLikeTextStream(std::span<const std::uint8_t> bytes);

/// Decodes a whole stream as the link's receiver does: samples with the
/// module's clock (the first kept sample at t = 0), device info as metadata,
/// the announced rate (else the median interval), and every counter of what
/// was skipped as LogStats and warnings. Throws InputError when no sample is in it.
[[nodiscard]] WalkLog decodeStreamFile(std::span<const std::uint8_t> bytes, const std::string& name,
                                       StreamKind kind);

}  // namespace footnav::io
