#include "ui/track_raster.hpp"

#include <QPainter>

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
  // The coverage buffers come with the first segment (a layer without a
  // track, as while a walk loads, needs none; memory is the window's budget).
  if (m_cover.size() != static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h)) {
    std::vector<std::uint8_t>().swap(m_cover);
    std::vector<std::uint8_t>().swap(m_run);
  }
  m_runPixels.clear();
  m_x0 = m_w;
  m_y0 = m_h;
  m_x1 = m_y1 = -1;
}

void TrackRaster::prepare(int w, int h) {
  const std::size_t n =
      static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(h, 0));
  if (m_cover.size() == n) return;
  m_cover.assign(n, 0);
  m_run.assign(n, 0);
}

void TrackRaster::setWidth(double width) {
  if (width == m_width) return;
  m_width = width;
  const double r = 0.5 * width;
  m_R = r + 0.5;  // beyond this a pixel centre gets nothing
  m_R2 = m_R * m_R;
  const double full = std::min(1.0, width);  // a line under a pixel wide never covers one
  const double inner = r - 0.5;              // within this a pixel is covered to `full`
  m_inner2 = inner > 0.0 ? inner * inner : -1.0;
  m_fullByte = static_cast<std::uint8_t>(full * 255.0 + 0.5);
  // Coverage by squared distance, so a pixel costs no square root.
  m_lutScale = double(kLut) / m_R2;
  for (int i = 0; i <= kLut; ++i) {
    const double d = std::sqrt((i + 0.5) / m_lutScale);
    m_lut[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::clamp(std::min(full, m_R - d), 0.0, 1.0) * 255.0 + 0.5);
  }
}

void TrackRaster::segment(QPointF a, QPointF b, double width) {
  if (m_w <= 0 || m_h <= 0 || !(width > 0.0)) return;
  const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
  if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return;
  setWidth(width);
  if (m_cover.empty()) {
    const std::size_t n = static_cast<std::size_t>(m_w) * static_cast<std::size_t>(m_h);
    m_cover.assign(n, 0);
    m_run.assign(n, 0);
  }
  const double R = m_R, R2 = m_R2;
  const double top = std::min(ay, by) - R - 0.5, bottom = std::max(ay, by) + R - 0.5;
  const double leftmost = std::min(ax, bx) - R - 0.5, rightmost = std::max(ax, bx) + R - 0.5;
  if (bottom < 0.0 || top > m_h - 1 || rightmost < 0.0 || leftmost > m_w - 1) return;
  const int y0 = static_cast<int>(std::ceil(std::max(top, 0.0)));
  const int y1 = static_cast<int>(std::floor(std::min(bottom, m_h - 1.0)));
  const int bx0 = static_cast<int>(std::ceil(std::max(leftmost, 0.0)));
  const int bx1 = static_cast<int>(std::floor(std::min(rightmost, m_w - 1.0)));
  if (y1 < y0 || bx1 < bx0) return;
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  const double invLen2 = len2 > 0.0 ? 1.0 / len2 : 0.0;
  // A short segment (nearly all of a track's pixel steps) is its box; a long
  // one is the span of each row, so its cost stays its area.
  const bool small = (bx1 - bx0 + 1) * (y1 - y0 + 1) <= 96;
  const double rLen = small ? 0.0 : R * std::sqrt(len2);
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    const double ey = py - ay;
    int x0 = bx0, x1 = bx1;
    if (!small) {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      discSpan(ax, ey, R2, lo, hi);
      discSpan(bx, py - by, R2, lo, hi);
      if (len2 > 0.0) bandSpan(ax, ey, dx, dy, len2, rLen, lo, hi);
      if (!(lo <= hi)) continue;
      const double left = lo - 0.5, right = hi - 0.5;
      if (right < 0.0 || left > m_w - 1) continue;
      x0 = static_cast<int>(std::ceil(std::max(left, 0.0)));
      x1 = static_cast<int>(std::floor(std::min(right, m_w - 1.0)));
    }
    const std::size_t rowStart = static_cast<std::size_t>(y) * m_w;
    std::uint8_t* row = m_run.data() + rowStart;
    const double eyDy = ey * dy;
    for (int x = x0; x <= x1; ++x) {
      const double ex = x + 0.5 - ax;
      const double t = std::clamp((ex * dx + eyDy) * invLen2, 0.0, 1.0);
      const double qx = ex - t * dx, qy = ey - t * dy;
      const double d2 = qx * qx + qy * qy;
      if (d2 >= R2) continue;
      const std::uint8_t v =
          d2 <= m_inner2 ? m_fullByte : m_lut[static_cast<std::size_t>(d2 * m_lutScale)];
      if (v > row[x]) {
        if (row[x] == 0) m_runPixels.push_back(static_cast<std::uint32_t>(rowStart + x));
        row[x] = v;
      }
    }
  }
  m_x0 = std::min(m_x0, bx0);
  m_x1 = std::max(m_x1, bx1);
  m_y0 = std::min(m_y0, y0);
  m_y1 = std::max(m_y1, y1);
}

void TrackRaster::disc(QPointF centre, double radius, const QColor& fill, const QColor& pen,
                       double penWidth) {
  if (!m_target || m_w <= 0 || m_h <= 0) return;
  const double cx = centre.x(), cy = centre.y();
  if (!std::isfinite(cx) || !std::isfinite(cy) || std::abs(cx) > 1e6 || std::abs(cy) > 1e6) return;
  const double fx = std::floor(cx), fy = std::floor(cy);
  const int px = static_cast<int>(std::floor((cx - fx) * kPhases));
  const int py = static_cast<int>(std::floor((cy - fy) * kPhases));
  const QImage& sprite = discSprite(radius, fill, pen, penWidth, px, py);
  const int half = sprite.width() / 2;
  const int ox = static_cast<int>(fx) - half, oy = static_cast<int>(fy) - half;
  for (int j = 0; j < sprite.height(); ++j) {
    const int y = oy + j;
    if (y < 0 || y >= m_h) continue;
    const auto* src = reinterpret_cast<const std::uint32_t*>(sprite.constScanLine(j));
    auto* dst = reinterpret_cast<std::uint32_t*>(m_target->scanLine(y));
    for (int i = 0; i < sprite.width(); ++i) {
      const int x = ox + i;
      const std::uint32_t sp = src[i];
      if (x < 0 || x >= m_w || sp == 0) continue;
      // Source over, premultiplied.
      const std::uint32_t ia = 255 - (sp >> 24);
      const std::uint32_t d = dst[x];
      dst[x] = ((((sp >> 24) & 0xFF) + mul255(((d >> 24) & 0xFF) * ia)) << 24) |
               ((((sp >> 16) & 0xFF) + mul255(((d >> 16) & 0xFF) * ia)) << 16) |
               ((((sp >> 8) & 0xFF) + mul255(((d >> 8) & 0xFF) * ia)) << 8) |
               ((sp & 0xFF) + mul255((d & 0xFF) * ia));
    }
  }
}

const QImage& TrackRaster::discSprite(double radius, const QColor& fill, const QColor& pen,
                                      double penWidth, int phaseX, int phaseY) {
  for (const Sprite& s : m_sprites) {
    if (s.radius == radius && s.fill == fill && s.pen == pen && s.penWidth == penWidth &&
        s.phaseX == phaseX && s.phaseY == phaseY)
      return s.image;
  }
  // QPainter's own ellipse, drawn once per sub-pixel phase onto a clear
  // image: blending that image gives what drawing the ellipse there gives
  // (source over is associative), within a quarter of a pixel of the place.
  const int half = static_cast<int>(std::ceil(radius + penWidth)) + 2;
  QImage img(2 * half + 1, 2 * half + 1, QImage::Format_ARGB32_Premultiplied);
  img.fill(Qt::transparent);
  {
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setPen(QPen(pen, penWidth));
    p.setBrush(fill);
    p.drawEllipse(QPointF(half + (phaseX + 0.5) / kPhases, half + (phaseY + 0.5) / kPhases), radius,
                  radius);
  }
  m_sprites.push_back(Sprite{radius, penWidth, fill, pen, phaseX, phaseY, std::move(img)});
  return m_sprites.back().image;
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
