// Decimation to the pixel width before anything touches a chart series
// (architecture.md "Panels", Serial Studio's DSP.h): the points in each pixel
// column are reduced to their minimum and maximum, in time order, so spikes
// survive and a long walk costs at most two points per column.
#pragma once

#include <QList>
#include <QPointF>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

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

/// Calls f(const T* p, std::size_t count) over the contiguous runs of slots
/// [first, last) of a chunked store (slots within a chunk are contiguous).
template <typename Store, typename F>
void forEachSpan(const Store& store, std::size_t first, std::size_t last, F f) {
  constexpr std::size_t K = Store::kChunkSize;
  for (std::size_t i = first; i < last;) {
    const std::size_t end = std::min(last, (i / K + 1) * K);
    f(&store[i], end - i);
    i = end;
  }
}

/// Min/max decimation of N lines over the same store in one pass: valuesOf(slot)
/// gives the N values of a slot; outs[k] receives line k (null: not wanted).
/// Each line gets at most 2 * columns (+2) points over [t0, t1], the minimum
/// and maximum of each pixel column in time order (all points when there are
/// few); non-finite values are dropped at the door. One pass for N lines reads
/// the store (48 or 168 bytes a slot) once, not N times (tests/ui/tst_decimate
/// checks each line against the per-line decimation it replaced).
template <std::size_t N, typename Store, typename TimeOf, typename ValuesOf>
void decimateMinMaxN(const Store& store, std::size_t n, double t0, double t1, int columns,
                     TimeOf timeOf, ValuesOf valuesOf, const std::array<QList<QPointF>*, N>& outs) {
  for (QList<QPointF>* o : outs) {
    if (o) o->clear();
  }
  if (n == 0 || columns <= 0 || !(t1 > t0)) return;
  const auto [first, last] = visibleRange(store, n, t0, t1, timeOf);
  if (last <= first) return;
  const std::size_t count = last - first;
  using Slot = std::remove_cvref_t<decltype(store[0])>;
  if (count <= static_cast<std::size_t>(2 * columns)) {
    for (QList<QPointF>* o : outs) {
      if (o) o->reserve(static_cast<qsizetype>(count));
    }
    forEachSpan(store, first, last, [&](const Slot* p, std::size_t m) {
      for (const Slot* end = p + m; p != end; ++p) {
        const double t = timeOf(*p);
        const std::array<double, N> v = valuesOf(*p);
        for (std::size_t k = 0; k < N; ++k) {
          if (outs[k] && std::isfinite(v[k])) outs[k]->append(QPointF(t, v[k]));
        }
      }
    });
    return;
  }
  for (QList<QPointF>* o : outs) {
    if (o) o->reserve(2 * columns + 2);
  }
  const double colWidth = (t1 - t0) / columns;
  std::array<double, N> vMin, vMax, tMin, tMax;
  auto closeColumn = [&] {
    for (std::size_t k = 0; k < N; ++k) {
      if (!outs[k] || vMin[k] > vMax[k]) continue;  // a column of non-finite values only
      QList<QPointF>& out = *outs[k];
      if (tMin[k] <= tMax[k]) {
        out.append(QPointF(tMin[k], vMin[k]));
        if (tMax[k] != tMin[k]) out.append(QPointF(tMax[k], vMax[k]));
      } else {
        out.append(QPointF(tMax[k], vMax[k]));
        out.append(QPointF(tMin[k], vMin[k]));
      }
    }
  };
  double colEnd = 0.0;
  bool open = false;
  forEachSpan(store, first, last, [&](const Slot* p, std::size_t m) {
    for (const Slot* end = p + m; p != end; ++p) {
      const double t = timeOf(*p);
      if (!open || !(t < colEnd)) {
        // A new column; its first point always belongs to it (rounding may put it on colEnd).
        if (open) closeColumn();
        open = true;
        colEnd = t0 + (std::floor((t - t0) / colWidth) + 1) * colWidth;
        vMin.fill(INFINITY);
        vMax.fill(-INFINITY);
        tMin.fill(t);
        tMax.fill(t);
      }
      const std::array<double, N> v = valuesOf(*p);
      for (std::size_t k = 0; k < N; ++k) {
        if (!std::isfinite(v[k])) continue;
        if (v[k] < vMin[k]) {
          vMin[k] = v[k];
          tMin[k] = t;
        }
        if (v[k] > vMax[k]) {
          vMax[k] = v[k];
          tMax[k] = t;
        }
      }
    }
  });
  if (open) closeColumn();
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

/// The smallest step of 1, 2, 2.5 or 5 times a power of ten that cuts
/// [lo, hi] into at most `maxTicks` intervals (axis ticks on round values).
[[nodiscard]] inline double niceTickStep(double lo, double hi, int maxTicks) {
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span) || maxTicks < 1) return 1.0;
  const double raw = span / maxTicks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  }
  return 10.0 * mag;
}

/// Decimals that print every multiple of `step` exactly ("%.*f").
[[nodiscard]] inline int stepDecimals(double step) {
  int d = 0;
  for (double s = step; d < 9 && std::abs(s - std::round(s)) > 1e-6 * std::max(1.0, s); s *= 10)
    ++d;
  return d;
}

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
