#include "ui/track_raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace footnav::ui {

namespace {
/// x * a / 255 for bytes, rounded as Qt's BYTE_MUL does.
inline std::uint32_t mul255(std::uint32_t x) { return (x + (x >> 8) + 0x80) >> 8; }

/// Widens [lo, hi] by the x values on row y at which the point (x, y) lies in
/// the band {0 <= (p - a).d <= |d|^2, |(p - a) x d| <= R |d|} around the
/// segment's body (the end discs are added by the caller).
void bandSpan(double ax, double ey, double dx, double dy, double len2, double rLen, double& lo,
              double& hi) {
  double sLo = -std::numeric_limits<double>::infinity();
  double sHi = std::numeric_limits<double>::infinity();
  // Along the segment: 0 <= (x - ax) dx + ey dy <= len2.
  const double along = ey * dy;
  if (dx != 0.0) {
    double u = (0.0 - along) / dx, v = (len2 - along) / dx;
    if (u > v) std::swap(u, v);
    sLo = std::max(sLo, ax + u);
    sHi = std::min(sHi, ax + v);
  } else if (along < 0.0 || along > len2) {
    return;
  }
  // Across it: |(x - ax) dy - ey dx| <= R |d|.
  const double across = ey * dx;
  if (dy != 0.0) {
    double u = (across - rLen) / dy, v = (across + rLen) / dy;
    if (u > v) std::swap(u, v);
    sLo = std::max(sLo, ax + u);
    sHi = std::min(sHi, ax + v);
  } else if (std::abs(across) > rLen) {
    return;
  }
  if (sLo <= sHi) {
    lo = std::min(lo, sLo);
    hi = std::max(hi, sHi);
  }
}

void discSpan(double cx, double ey, double r2, double& lo, double& hi) {
  const double h2 = r2 - ey * ey;
  if (h2 <= 0.0) return;
  const double h = std::sqrt(h2);
  lo = std::min(lo, cx - h);
  hi = std::max(hi, cx + h);
}
}  // namespace

void TrackRaster::begin(QImage* target) {
  m_target = target;
  m_w = target ? target->width() : 0;
  m_h = target ? target->height() : 0;
  const std::size_t n = static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h);
  if (m_cover.size() != n) {
    m_cover.assign(n, 0);
    m_run.assign(n, 0);
  }
  m_runPixels.clear();
  m_x0 = m_w;
  m_y0 = m_h;
  m_x1 = m_y1 = -1;
}

void TrackRaster::segment(QPointF a, QPointF b, double width) {
  if (m_w <= 0 || m_h <= 0 || !(width > 0.0)) return;
  const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return;
  const double r = 0.5 * width;
  const double R = r + 0.5;  // beyond this a pixel centre gets nothing
  const double R2 = R * R;
  const double full = std::min(1.0, width);  // a line under a pixel wide never covers one
  const double inner = r - 0.5;              // within this a pixel is covered to `full`
  const double inner2 = inner > 0.0 ? inner * inner : -1.0;
  const std::uint8_t fullByte = static_cast<std::uint8_t>(full * 255.0 + 0.5);

  const double top = std::min(ay, by) - R - 0.5, bottom = std::max(ay, by) + R - 0.5;
  if (bottom < 0.0 || top > m_h - 1) return;
  const int y0 = static_cast<int>(std::ceil(std::max(top, 0.0)));
  const int y1 = static_cast<int>(std::floor(std::min(bottom, m_h - 1.0)));
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double rLen = R * std::sqrt(len2);
  const double invLen2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    const double ey = py - ay;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    discSpan(ax, ey, R2, lo, hi);
    discSpan(bx, py - by, R2, lo, hi);
    if (len2 > 0.0) bandSpan(ax, ey, dx, dy, len2, rLen, lo, hi);
    if (!(lo <= hi)) continue;
    const double left = lo - 0.5, right = hi - 0.5;
    if (right < 0.0 || left > m_w - 1) continue;
    const int x0 = static_cast<int>(std::ceil(std::max(left, 0.0)));
    const int x1 = static_cast<int>(std::floor(std::min(right, m_w - 1.0)));
    if (x1 < x0) continue;
    const std::size_t rowStart = static_cast<std::size_t>(y) * m_w;
    std::uint8_t* row = m_run.data() + rowStart;
    bool touched = false;
    for (int x = x0; x <= x1; ++x) {
      const double ex = x + 0.5 - ax;
      const double t = std::clamp((ex * dx + ey * dy) * invLen2, 0.0, 1.0);
      const double qx = ex - t * dx, qy = ey - t * dy;
      const double d2 = qx * qx + qy * qy;
      if (d2 >= R2) continue;
      const std::uint8_t v =
          d2 <= inner2 ? fullByte
                       : static_cast<std::uint8_t>(std::min(full, R - std::sqrt(d2)) * 255.0 + 0.5);
      if (v > row[x]) {
        if (row[x] == 0) m_runPixels.push_back(static_cast<std::uint32_t>(rowStart + x));
        row[x] = v;
      }
      touched = true;
    }
    if (touched) {
      m_x0 = std::min(m_x0, x0);
      m_x1 = std::max(m_x1, x1);
      m_y0 = std::min(m_y0, y);
      m_y1 = std::max(m_y1, y);
    }
  }
}

void TrackRaster::endRun() {
  for (const std::uint32_t i : m_runPixels) {
    const std::uint32_t a = m_run[i], b = m_cover[i];
    m_cover[i] = static_cast<std::uint8_t>(a + b - mul255(a * b));
    m_run[i] = 0;
  }
  m_runPixels.clear();
}

void TrackRaster::flush(const QColor& color) {
  endRun();
  m_lastBlended = 0;
  if (!m_target || m_x1 < m_x0 || m_y1 < m_y0) return;
  const std::uint32_t cr = static_cast<std::uint32_t>(color.red());
  const std::uint32_t cg = static_cast<std::uint32_t>(color.green());
  const std::uint32_t cb = static_cast<std::uint32_t>(color.blue());
  for (int y = m_y0; y <= m_y1; ++y) {
    std::uint8_t* cov = m_cover.data() + static_cast<std::size_t>(y) * m_w;
    auto* dst = reinterpret_cast<std::uint32_t*>(m_target->scanLine(y));
    int x = m_x0;
    while (x <= m_x1) {
      // Eight empty pixels at a time.
      if (x + 8 <= m_x1 + 1) {
        std::uint64_t word;
        std::memcpy(&word, cov + x, sizeof word);
        if (word == 0) {
          x += 8;
          continue;
        }
      }
      const std::uint32_t a = cov[x];
      if (a != 0) {
        cov[x] = 0;
        ++m_lastBlended;
        const std::uint32_t d = dst[x];
        const std::uint32_t ia = 255 - a;
        // Source over, premultiplied: opaque colour times coverage, plus what was there times the
        // rest.
        const std::uint32_t oa = mul255(255 * a + ((d >> 24) & 0xFF) * ia);
        const std::uint32_t orr = mul255(cr * a + ((d >> 16) & 0xFF) * ia);
        const std::uint32_t og = mul255(cg * a + ((d >> 8) & 0xFF) * ia);
        const std::uint32_t ob = mul255(cb * a + (d & 0xFF) * ia);
        dst[x] = (oa << 24) | (orr << 16) | (og << 8) | ob;
      }
      ++x;
    }
  }
  m_x0 = m_w;
  m_y0 = m_h;
  m_x1 = m_y1 = -1;
}

}  // namespace footnav::ui
