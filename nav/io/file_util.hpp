// Whole-file reads and buffered writes shared by the nav/io readers and writers.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace footnav::io::detail {

/// The whole file in one read; throws InputError(path, 0, ...) when it cannot.
[[nodiscard]] std::string readWholeFile(const std::string& path);

/// Writes `buf` to `os` and clears it once it holds about 1 MB (always when `force`).
void writeChunk(std::ostream& os, std::string& buf, bool force);

/// Opens `path` for writing, runs `body`, checks the stream; throws
/// std::runtime_error "PATH: cannot open for writing: reason" on failure.
void writeFile(const std::string& path, const std::function<void(std::ostream&)>& body);

/// Appends "# key: value\n" with any newline in key or value turned into a space.
void appendMetaLine(std::string& out, const std::string& key, const std::string& value);

}  // namespace footnav::io::detail
