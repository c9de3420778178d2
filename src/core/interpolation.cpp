#include "core/interpolation.hpp"

#include <algorithm>
#include <cassert>

namespace bladesail {

LinearTable::LinearTable(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  assert(!x_.empty() && x_.size() == y_.size());
  assert(std::is_sorted(x_.begin(), x_.end()));
}

std::size_t LinearTable::segment(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - x_.begin() - 1, 0));
  return std::min(i, x_.size() - 2);
}

double LinearTable::operator()(double x) const {
  if (x_.size() == 1 || x <= x_.front()) return y_.front();
  if (x >= x_.back()) return y_.back();
  const std::size_t i = segment(x);
  const double t = (x - x_[i]) / (x_[i + 1] - x_[i]);
  const double v = y_[i] + t * (y_[i + 1] - y_[i]);
  // The rounded difference can carry v one ulp past y[i+1] just below the
  // knot; clamping keeps the value within its segment (hence monotone for
  // monotone data) and changes nothing else.
  return std::clamp(v, std::min(y_[i], y_[i + 1]), std::max(y_[i], y_[i + 1]));
}

double LinearTable::slope(double x) const {
  if (x_.size() == 1 || x < x_.front() || x > x_.back()) return 0.0;
  const std::size_t i = segment(x);
  return (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
}

}  // namespace bladesail
