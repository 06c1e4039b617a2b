// display decimation: min/max per bucket (extremes kept), evenly spread animation frames
#include "fuzzyforce/view/decimate.hpp"

#include <algorithm>
#include <cmath>

namespace fuzzyforce::view {

std::vector<std::size_t> extreme_rows(const std::vector<const std::vector<double>*>& series,
                                      std::size_t n, std::size_t max_points) {
  std::vector<std::size_t> rows;
  if (n == 0) return rows;
  if (n <= max_points) {
    rows.resize(n);
    for (std::size_t i = 0; i < n; ++i) rows[i] = i;
    return rows;
  }
  const std::size_t per_bucket = 2 * std::max<std::size_t>(series.size(), 1);
  const std::size_t buckets = std::max<std::size_t>(max_points / per_bucket, 1);
  rows.reserve(buckets * per_bucket + 2);
  rows.push_back(0);
  for (std::size_t b = 0; b < buckets; ++b) {
    // rows [lo, hi) of bucket b: the n rows cut as evenly as integers allow
    const std::size_t lo = b * n / buckets, hi = (b + 1) * n / buckets;
    if (lo >= hi) continue;
    for (const std::vector<double>* s : series) {
      std::size_t imin = hi, imax = hi;
      for (std::size_t i = lo; i < hi; ++i) {
        const double v = (*s)[i];
        if (std::isnan(v)) continue;
        if (imin == hi || v < (*s)[imin]) imin = i;
        if (imax == hi || v > (*s)[imax]) imax = i;
      }
      if (imin != hi) rows.push_back(imin);
      if (imax != hi) rows.push_back(imax);
    }
  }
  rows.push_back(n - 1);
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

std::vector<std::size_t> even_rows(std::size_t n, std::size_t count) {
  std::vector<std::size_t> rows;
  if (n == 0) return rows;
  count = std::max<std::size_t>(count, 2);
  if (n <= count) {
    rows.resize(n);
    for (std::size_t i = 0; i < n; ++i) rows[i] = i;
    return rows;
  }
  rows.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    // k (n - 1) / (count - 1), rounded to the nearest row
    rows.push_back((k * (n - 1) * 2 + (count - 1)) / (2 * (count - 1)));
  }
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

std::vector<double> pick(const std::vector<double>& values, const std::vector<std::size_t>& rows) {
  std::vector<double> out;
  out.reserve(rows.size());
  for (const std::size_t r : rows) out.push_back(values[r]);
  return out;
}

}  // namespace fuzzyforce::view
