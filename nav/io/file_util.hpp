// Whole-file reads and buffered writes shared by the nav/io readers and writers.
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>

namespace footnav::io::detail {

/// Asks the kernel to back [p, p + bytes) with huge pages when it first
/// touches it (Linux transparent huge pages in "madvise" mode, Debian's
/// default); a no-op elsewhere or for small blocks. Call it on a large buffer
/// between allocating and filling it: an hour's walk touches some 300 MB, and
/// at 4 KB a page the page faults cost more than parsing it.
void adviseHugePages(void* p, std::size_t bytes);

/// std::vector::reserve(n), with adviseHugePages on the new storage.
template <typename Vec>
void reserveHuge(Vec& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(typename Vec::value_type));
}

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
