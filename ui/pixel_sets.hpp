// What the floor plan's cached layer already shows, per estimator: the
// pixel-to-pixel steps of its track and the pixels holding a footfall.
// An hour's track makes ~2e5 lookups per redraw; in a node-based hash set
// each was a cache miss or two (38 ms of the hour's first paint). Here a step
// to a pixel at most three away (nearly every step of a track decimated at
// 1.5 px) is one bit of a word per pixel of the layer, a footfall another,
// and only longer steps or pixels off the layer go to a hash set.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

namespace footnav::ui {

class PixelSets {
 public:
  /// Forgets everything; the layer is w x h pixels.
  void reset(int w, int h) {
    w = w > 0 ? w : 0;
    h = h > 0 ? h : 0;
    if (w != m_w || h != m_h) {
      // Allocated at the first insert: a layer with no track needs none.
      m_w = w;
      m_h = h;
      std::vector<std::uint32_t>().swap(m_bits);
    } else if (!m_bits.empty() && m_rowLo <= m_rowHi) {
      // Only the rows written since the last reset (a live walk's layer is
      // rebuilt at every pan or follow step).
      std::fill(m_bits.begin() + static_cast<std::ptrdiff_t>(index(0, m_rowLo)),
                m_bits.begin() + static_cast<std::ptrdiff_t>(index(0, m_rowHi + 1)), 0u);
    }
    m_rowLo = m_h;
    m_rowHi = -1;
    m_farSteps.clear();
    m_farDots.clear();
  }

  /// Makes the bits for a w x h layer now (they come with the first insert
  /// otherwise): a walk that starts loading can have them faulted in while
  /// the worker reads, not in its first paint.
  void prepare(int w, int h) {
    if (w != m_w || h != m_h) reset(w, h);
    if (m_bits.empty())
      m_bits.assign(static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h), 0);
  }

  /// Inserts the undirected step between pixels a and b (a != b); `farKey`
  /// names it when it does not fit a bit. True if it was not there.
  bool insertStep(int ax, int ay, int bx, int by, std::uint64_t farKey) {
    // The step is kept at its first pixel in row order.
    if (by < ay || (by == ay && bx < ax)) {
      std::swap(ax, bx);
      std::swap(ay, by);
    }
    const int dx = bx - ax, dy = by - ay;
    if (inside(ax, ay) && dy <= 3 && dx >= -3 && dx <= 3) {
      // dy 0: dx 1..3 (bits 0-2); dy 1..3: dx -3..3 (bits 3-9, 10-16, 17-23).
      const int bit = dy == 0 ? dx - 1 : 3 + (dy - 1) * 7 + (dx + 3);
      std::uint32_t& word = at(ax, ay);
      const std::uint32_t mask = 1u << bit;
      if (word & mask) return false;
      word |= mask;
      return true;
    }
    return m_farSteps.insert(farKey).second;
  }

  /// Inserts pixel (x, y) as holding a footfall; `farKey` names it off the
  /// layer. True if it was not there.
  bool insertDot(int x, int y, std::uint64_t farKey) {
    if (inside(x, y)) {
      std::uint32_t& word = at(x, y);
      if (word & kDot) return false;
      word |= kDot;
      return true;
    }
    return m_farDots.insert(farKey).second;
  }

 private:
  [[nodiscard]] bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < m_w && y < m_h; }
  std::uint32_t& at(int x, int y) {
    if (m_bits.empty())
      m_bits.assign(static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h), 0);
    m_rowLo = std::min(m_rowLo, y);
    m_rowHi = std::max(m_rowHi, y);
    return m_bits[index(x, y)];
  }
  [[nodiscard]] std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(m_w) +
           static_cast<std::size_t>(x);
  }

  static constexpr std::uint32_t kDot = 1u << 31;
  int m_w = 0, m_h = 0;
  int m_rowLo = 0, m_rowHi = -1;      // rows written since the last reset
  std::vector<std::uint32_t> m_bits;  // per pixel: steps from it, and a footfall
  std::unordered_set<std::uint64_t> m_farSteps, m_farDots;
};

}  // namespace footnav::ui
