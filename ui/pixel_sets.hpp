// What the floor plan's cached layer already shows, per estimator: the
// pixel-to-pixel steps of its track and the pixels holding a footfall.
// An hour's track makes ~2e5 lookups per redraw; in a node-based hash set
// each was a cache miss or two (38 ms of the hour's first paint). Here a step
// to a pixel at most two away (nearly every step of a track decimated at
// 1.5 px) is one bit of a word per pixel of the layer, and only longer steps
// or pixels off the layer go to a hash set, keyed as before.
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

namespace footnav::ui {

class PixelSets {
 public:
  /// Forgets everything; the layer is w x h pixels.
  void reset(int w, int h) {
    m_w = w > 0 ? w : 0;
    m_h = h > 0 ? h : 0;
    const std::size_t n = static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h);
    m_steps.assign(n, 0);
    m_dots.assign(n, 0);
    m_farSteps.clear();
    m_farDots.clear();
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
    if (inside(ax, ay) && dy <= 2 && dx >= -2 && dx <= 2) {
      // dy 0: dx 1, 2 (bits 0-1); dy 1: dx -2..2 (bits 2-6); dy 2: dx -2..2 (bits 7-11).
      const int bit = dy == 0 ? dx - 1 : 2 + (dy - 1) * 5 + (dx + 2);
      std::uint16_t& word = m_steps[index(ax, ay)];
      const auto mask = static_cast<std::uint16_t>(1u << bit);
      if (word & mask) return false;
      word = static_cast<std::uint16_t>(word | mask);
      return true;
    }
    return m_farSteps.insert(farKey).second;
  }

  /// Inserts pixel (x, y) as holding a footfall; `farKey` names it off the
  /// layer. True if it was not there.
  bool insertDot(int x, int y, std::uint64_t farKey) {
    if (inside(x, y)) {
      std::uint8_t& d = m_dots[index(x, y)];
      if (d) return false;
      d = 1;
      return true;
    }
    return m_farDots.insert(farKey).second;
  }

 private:
  [[nodiscard]] bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < m_w && y < m_h; }
  [[nodiscard]] std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(m_w) +
           static_cast<std::size_t>(x);
  }

  int m_w = 0, m_h = 0;
  std::vector<std::uint16_t> m_steps;
  std::vector<std::uint8_t> m_dots;
  std::unordered_set<std::uint64_t> m_farSteps, m_farDots;
};

}  // namespace footnav::ui
