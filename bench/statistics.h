// Small statistics for the benchmarks: medians of noisy timings and the
// growth exponent of a power law fitted in log-log space.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace interlock::bench {

// Median of a nonempty sample (mean of the middle two for an even count).
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
}

struct PowerLaw {
  double exponent = 0;  // y ~ c x^exponent
  std::size_t points = 0;
};

// Least squares of log y against log x over the points with x, y > 0 (a
// zero time or LP count has no logarithm); nullopt without two distinct x.
inline std::optional<PowerLaw> fit_power_law(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (x[i] > 0 && y[i] > 0) lx.push_back(std::log(x[i])), ly.push_back(std::log(y[i]));
  if (lx.size() < 2) return std::nullopt;
  const double n = static_cast<double>(lx.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) mx += lx[i] / n, my += ly[i] / n;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < lx.size(); ++i) sxx += (lx[i] - mx) * (lx[i] - mx), sxy += (lx[i] - mx) * (ly[i] - my);
  if (sxx <= 0) return std::nullopt;
  return PowerLaw{sxy / sxx, lx.size()};
}

}  // namespace interlock::bench
