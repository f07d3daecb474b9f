// A two-stage pipeline across two threads: the producer (the caller) fills
// batches, a consumer thread takes them in order. Used where the navigation
// pipeline runs over a whole recording and turning its epochs into track
// rows or records costs about as much again (footnav-cli process, the
// worker opening or re-running a walk): on two cores the two stages overlap.
// Spent batches come back to the producer, so after the first few nothing
// is allocated. Plain C++ (no Qt): the consumer is a std::thread.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace footnav::app {

template <typename T>
class BatchHandoff {
 public:
  /// `consume` runs on the consumer thread, once per batch, in order.
  explicit BatchHandoff(std::function<void(const std::vector<T>&)> consume,
                        std::size_t batchSize = 2048)
      : m_consume(std::move(consume)), m_batchSize(batchSize), m_thread([this] { loop(); }) {
    m_buffer.reserve(m_batchSize + 64);
  }
  ~BatchHandoff() { close(); }
  BatchHandoff(const BatchHandoff&) = delete;
  BatchHandoff& operator=(const BatchHandoff&) = delete;

  /// The producer's current batch: append to it, then call handOverIfFull().
  [[nodiscard]] std::vector<T>& buffer() { return m_buffer; }

  void handOverIfFull() {
    if (m_buffer.size() >= m_batchSize) handOver(false);
  }

  /// Hands over what is left and waits until the consumer has taken all of
  /// it. Afterwards the caller may touch what the consumer wrote.
  void close() {
    if (!m_thread.joinable()) return;
    handOver(true);
    m_thread.join();
  }

 private:
  void handOver(bool last) {
    {
      std::lock_guard lock(m_mutex);
      if (!m_buffer.empty()) m_full.push_back(std::move(m_buffer));
      m_done = last;
      m_buffer.clear();
      if (!m_spare.empty()) {
        m_buffer = std::move(m_spare.back());
        m_spare.pop_back();
      }
    }
    m_ready.notify_one();
    if (!last && m_buffer.capacity() < m_batchSize + 64) m_buffer.reserve(m_batchSize + 64);
  }

  void loop() {
    std::vector<T> batch;
    for (;;) {
      {
        std::unique_lock lock(m_mutex);
        if (!batch.empty()) {
          batch.clear();
          m_spare.push_back(std::move(batch));
        }
        m_ready.wait(lock, [this] { return m_done || !m_full.empty(); });
        if (m_full.empty()) return;
        batch = std::move(m_full.front());
        m_full.pop_front();
      }
      m_consume(batch);
    }
  }

  std::function<void(const std::vector<T>&)> m_consume;
  std::size_t m_batchSize;
  std::vector<T> m_buffer;
  std::mutex m_mutex;
  std::condition_variable m_ready;
  std::deque<std::vector<T>> m_full;
  std::vector<std::vector<T>> m_spare;
  bool m_done = false;
  std::thread m_thread;  // last: starts after every member above exists
};

}  // namespace footnav::app
