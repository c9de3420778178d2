// Piecewise-linear interpolation on a strictly increasing grid.
// Outside the grid the end values are held (clamped); callers that must not
// extrapolate check the range themselves. Exact at the knots; a value never
// leaves the range of its segment's two knot values (so monotone data give a
// monotone function), also under rounding.
#pragma once

#include <cstddef>
#include <vector>

namespace bladesail {

class LinearTable {
 public:
  LinearTable() = default;
  /// `x` strictly increasing, same length as `y`, at least one point
  /// (checked with assertions: input files are validated before this).
  LinearTable(std::vector<double> x, std::vector<double> y);

  double operator()(double x) const;
  /// Slope of the segment containing x (0 outside the grid).
  double slope(double x) const;
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  bool empty() const { return x_.empty(); }

 private:
  /// Index i with x_[i] <= x < x_[i+1], clamped to [0, n-2].
  std::size_t segment(double x) const;
  std::vector<double> x_, y_;
};

}  // namespace bladesail
