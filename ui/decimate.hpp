// Decimation to the pixel width before anything touches a chart series
// (architecture.md "Panels", Serial Studio's DSP.h): the points in each pixel
// column are reduced to their minimum and maximum, in time order, so spikes
// survive and a long walk costs at most two points per column.
#pragma once

#include <QList>
#include <QPointF>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace footnav::ui {

/// Index range [first, last) of a time-sorted store that covers [t0, t1],
/// widened by one point each side so lines run to the plot's edges.
template <typename Store, typename TimeOf>
[[nodiscard]] std::pair<std::size_t, std::size_t> visibleRange(const Store& store, std::size_t n,
                                                               double t0, double t1,
                                                               TimeOf timeOf) {
  std::size_t first = store.lowerBound(n, t0, timeOf);
  std::size_t last = store.lowerBound(n, t1, timeOf);
  if (first > 0) --first;
  if (last < n) ++last;
  return {first, last};
}

/// Appends to `out` at most 2 * columns (+2) points of value(i) over [t0, t1].
/// Non-finite values are dropped at the door.
template <typename Store, typename TimeOf, typename ValueOf>
void decimateMinMax(const Store& store, std::size_t n, double t0, double t1, int columns,
                    TimeOf timeOf, ValueOf valueOf, QList<QPointF>& out) {
  out.clear();
  if (n == 0 || columns <= 0 || !(t1 > t0)) return;
  const auto [first, last] = visibleRange(store, n, t0, t1, timeOf);
  if (last <= first) return;
  const std::size_t count = last - first;
  if (count <= static_cast<std::size_t>(2 * columns)) {
    out.reserve(static_cast<qsizetype>(count));
    for (std::size_t i = first; i < last; ++i) {
      const double v = valueOf(store[i]);
      if (std::isfinite(v)) out.append(QPointF(timeOf(store[i]), v));
    }
    return;
  }
  out.reserve(2 * columns + 2);
  const double colWidth = (t1 - t0) / columns;
  std::size_t i = first;
  while (i < last) {
    const double ti = timeOf(store[i]);
    const double col = std::floor((ti - t0) / colWidth);
    const double colEnd = t0 + (col + 1) * colWidth;
    double vMin = INFINITY, vMax = -INFINITY, tMin = ti, tMax = ti;
    // The first point always belongs to this column (rounding may put it on colEnd).
    for (bool firstPoint = true; i < last; ++i, firstPoint = false) {
      const double t = timeOf(store[i]);
      if (!firstPoint && !(t < colEnd)) break;
      const double v = valueOf(store[i]);
      if (!std::isfinite(v)) continue;
      if (v < vMin) {
        vMin = v;
        tMin = t;
      }
      if (v > vMax) {
        vMax = v;
        tMax = t;
      }
    }
    if (vMin > vMax) continue;  // a column of non-finite values only
    if (tMin <= tMax) {
      out.append(QPointF(tMin, vMin));
      if (tMax != tMin) out.append(QPointF(tMax, vMax));
    } else {
      out.append(QPointF(tMax, vMax));
      out.append(QPointF(tMin, vMin));
    }
  }
}

/// Lower/upper bounds of the y values of `points`, over all lists given.
struct YRange {
  double lo = INFINITY;
  double hi = -INFINITY;
  void add(const QList<QPointF>& pts) {
    for (const QPointF& p : pts) {
      lo = std::min(lo, p.y());
      hi = std::max(hi, p.y());
    }
  }
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] bool valid() const { return lo <= hi; }
};

/// Rounds [lo, hi] outward to a "nice" step, with a little headroom.
[[nodiscard]] inline YRange niceRange(YRange r, double minSpan) {
  if (!r.valid()) return {0.0, 1.0};
  double span = std::max(r.hi - r.lo, minSpan);
  const double mid = 0.5 * (r.hi + r.lo);
  r.lo = std::min(r.lo, mid - 0.5 * span);
  r.hi = std::max(r.hi, mid + 0.5 * span);
  span = (r.hi - r.lo) * 1.08;
  const double raw = span / 4.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * mag;
    if (step >= raw) break;
  }
  return {std::floor((r.lo - 0.04 * span) / step) * step,
          std::ceil((r.hi + 0.04 * span) / step) * step};
}

}  // namespace footnav::ui
