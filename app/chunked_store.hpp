// Append-only store in fixed-size chunks that never move once written
// (architecture.md, "Walk"). One writer (the worker thread) appends; any
// number of readers (the GUI thread) read [0, size()) without locks: the
// writer fills a slot, then publishes the new count with release order, so a
// reader that loads the count with acquire order sees every slot below it.
// The chunk directory is allocated once, so it never reallocates either.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>

namespace footnav::app {

template <typename T, std::size_t ChunkBits = 13, std::size_t MaxChunks = 8192>
class ChunkedStore {
  static_assert(std::is_trivially_copyable_v<T>, "slots are written once and read raw");

 public:
  static constexpr std::size_t kChunkSize = std::size_t{1} << ChunkBits;
  static constexpr std::size_t kCapacity = kChunkSize * MaxChunks;

  ChunkedStore() : m_dir(std::make_unique<std::atomic<T*>[]>(MaxChunks)) {}
  ~ChunkedStore() {
    for (std::size_t c = 0; c < MaxChunks; ++c) delete[] m_dir[c].load(std::memory_order_relaxed);
  }
  ChunkedStore(const ChunkedStore&) = delete;
  ChunkedStore& operator=(const ChunkedStore&) = delete;

  /// Writer only. Returns false (and keeps nothing) when the store is full;
  /// every such value is counted (dropped()), and the worker shows the count.
  bool append(const T& value) {
    const std::size_t n = m_size.load(std::memory_order_relaxed);
    if (n >= kCapacity) {
      m_dropped.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    const std::size_t c = n >> ChunkBits;
    T* chunk = m_dir[c].load(std::memory_order_relaxed);
    if (chunk == nullptr) {
      chunk = new T[kChunkSize];
      m_dir[c].store(chunk, std::memory_order_relaxed);
    }
    chunk[n & (kChunkSize - 1)] = value;
    m_size.store(n + 1, std::memory_order_release);
    return true;
  }

  /// Values refused because the store was full. Any thread.
  [[nodiscard]] std::uint64_t dropped() const { return m_dropped.load(std::memory_order_relaxed); }

  /// Number of slots a reader may read. Any thread.
  [[nodiscard]] std::size_t size() const { return m_size.load(std::memory_order_acquire); }
  [[nodiscard]] bool empty() const { return size() == 0; }

  /// Slot i; i must be below a size() this thread has read.
  [[nodiscard]] const T& operator[](std::size_t i) const {
    return m_dir[i >> ChunkBits].load(std::memory_order_relaxed)[i & (kChunkSize - 1)];
  }
  [[nodiscard]] const T& back(std::size_t n) const { return (*this)[n - 1]; }

  /// Bytes held by chunks (for the memory budget).
  [[nodiscard]] std::size_t bytes() const {
    const std::size_t chunks = (size() + kChunkSize - 1) >> ChunkBits;
    return chunks * kChunkSize * sizeof(T);
  }

  /// First index in [0, n) whose key(slot) >= x, for a key that never decreases.
  template <typename Key>
  [[nodiscard]] std::size_t lowerBound(std::size_t n, double x, Key key) const {
    std::size_t lo = 0;
    std::size_t hi = n;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (key((*this)[mid]) < x) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo;
  }

 private:
  std::unique_ptr<std::atomic<T*>[]> m_dir;
  std::atomic<std::uint64_t> m_dropped{0};
  std::atomic<std::size_t> m_size{0};
};

}  // namespace footnav::app
