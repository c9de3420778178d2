#include "optim/pareto_front.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace bladesail::optim {

namespace {

using Points = std::vector<std::vector<double>>;
using Pair = std::pair<double, double>;

/// The common number of objectives of `points` (0 for no point); throws when
/// a point has none or a different number than point 0.
std::size_t objective_count(const Points& points, const std::string& who) {
  if (points.empty()) return 0;
  const std::size_t m = points.front().size();
  if (m == 0) throw std::invalid_argument(who + ": point 0 has no objective");
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (points[i].size() != m) {
      throw std::invalid_argument(who + ": point " + std::to_string(i) + " has " +
                                  std::to_string(points[i].size()) + " objectives, point 0 has " +
                                  std::to_string(m));
    }
  }
  return m;
}

bool all_finite(const std::vector<double>& p) {
  return std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); });
}

void require_finite(const Points& points, const std::string& who) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!all_finite(points[i])) {
      throw std::invalid_argument(who + ": point " + std::to_string(i) +
                                  " has a non-finite objective");
    }
  }
}

/// The knee's precondition: no point of the front dominates another.
void require_mutually_nondominated(const Points& front) {
  for (std::size_t i = 0; i < front.size(); ++i) {
    for (std::size_t j = 0; j < front.size(); ++j) {
      if (dominates(front[j], front[i])) {
        throw std::invalid_argument("knee_point: point " + std::to_string(i) +
                                    " of the front is dominated by point " + std::to_string(j));
      }
    }
  }
}

/// `front` with each objective mapped to [0, 1] by its min and max (zero
/// range -> 0, so that a constant objective does not tilt the hyperplane).
Points normalized(const Points& front) {
  const std::size_t m = front.front().size();
  Points out(front.size(), std::vector<double>(m, 0.0));
  for (std::size_t k = 0; k < m; ++k) {
    double lo = front.front()[k], hi = lo;
    for (const auto& p : front) {
      lo = std::min(lo, p[k]);
      hi = std::max(hi, p[k]);
    }
    if (!(hi > lo)) continue;
    for (std::size_t i = 0; i < front.size(); ++i) out[i][k] = (front[i][k] - lo) / (hi - lo);
  }
  return out;
}

/// w with E w = (1, ..., 1) for the square matrix E (rows: the extremes), so
/// that the hyperplane through the rows is w·x = 1. Gaussian elimination with
/// partial pivoting; empty when E is singular (entries are in [0, 1], so an
/// absolute pivot threshold is meaningful).
std::vector<double> solve_for_unit_rhs(Points e) {
  constexpr double kSingularPivot = 1e-12;
  const std::size_t m = e.size();
  std::vector<double> rhs(m, 1.0);
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < m; ++r) {
      if (std::abs(e[r][c]) > std::abs(e[pivot][c])) pivot = r;
    }
    if (!(std::abs(e[pivot][c]) > kSingularPivot)) return {};
    std::swap(e[c], e[pivot]);
    std::swap(rhs[c], rhs[pivot]);
    for (std::size_t r = c + 1; r < m; ++r) {
      const double f = e[r][c] / e[c][c];
      for (std::size_t k = c; k < m; ++k) e[r][k] -= f * e[c][k];
      rhs[r] -= f * rhs[c];
    }
  }
  std::vector<double> w(m, 0.0);
  for (std::size_t c = m; c-- > 0;) {
    double s = rhs[c];
    for (std::size_t k = c + 1; k < m; ++k) s -= e[c][k] * w[k];
    w[c] = s / e[c][c];
  }
  return w;
}

/// Area of ∪ [p, r] over pairs sorted ascending (first, then second), all
/// strictly inside r: each point that lowers the best second so far adds the
/// strip between the two levels, which no earlier point (all with larger
/// second) covers and no later one (larger first) covers further left.
double area_2d(const std::vector<Pair>& sorted, double r1, double r2) {
  double area = 0.0, best_second = r2;
  for (const auto& [a, b] : sorted) {
    if (b < best_second) {
      area += (r1 - a) * (best_second - b);
      best_second = b;
    }
  }
  return area;
}

/// Adds p to a 2-D staircase (first ascending, second strictly descending),
/// dropping what p weakly dominates; a weakly dominated p is not added. Keeps
/// each slab of the 3-D sweep to its non-dominated points.
void insert_into_staircase(std::vector<Pair>& stairs, const Pair& p) {
  auto it = std::lower_bound(stairs.begin(), stairs.end(), p);
  if (it != stairs.begin() && std::prev(it)->second <= p.second) return;
  auto last = it;
  while (last != stairs.end() && last->second >= p.second) ++last;
  stairs.insert(stairs.erase(it, last), p);
}

/// Sweep over f3: between consecutive distinct f3 levels, the dominated set
/// is a prism on the 2-D region of the points at or below that level.
double volume_3d(Points inside, const std::vector<double>& ref) {
  std::sort(inside.begin(), inside.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
  std::vector<Pair> stairs;
  double volume = 0.0;
  for (std::size_t i = 0; i < inside.size();) {
    const double level = inside[i][2];
    for (; i < inside.size() && inside[i][2] == level; ++i) {
      insert_into_staircase(stairs, {inside[i][0], inside[i][1]});
    }
    const double next = i < inside.size() ? inside[i][2] : ref[2];
    volume += area_2d(stairs, ref[0], ref[1]) * (next - level);
  }
  return volume;
}

}  // namespace

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("dominates: points of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " objectives");
  }
  bool strictly = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!(a[i] <= b[i])) return false;
    strictly = strictly || a[i] < b[i];
  }
  return strictly;
}

std::vector<std::size_t> nondominated(const Points& points) {
  objective_count(points, "nondominated");
  std::vector<char> finite(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) finite[i] = all_finite(points[i]);
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < points.size(); ++i) {
    bool keep = finite[i];
    for (std::size_t j = 0; j < points.size() && keep; ++j) {
      if (j == i || !finite[j]) continue;
      keep = !dominates(points[j], points[i]) && !(j < i && points[j] == points[i]);
    }
    if (keep) kept.push_back(i);
  }
  return kept;
}

Knee knee_point(const Points& front) {
  const std::size_t m = objective_count(front, "knee_point");
  if (front.empty()) throw std::invalid_argument("knee_point: the front has no point");
  if (m < 2) throw std::invalid_argument("knee_point: a front needs at least 2 objectives");
  require_finite(front, "knee_point");
  require_mutually_nondominated(front);
  if (front.size() <= 2) return {0, 0.0};
  const Points f = normalized(front);
  Points extremes;
  for (std::size_t k = 0; k < m; ++k) {
    const auto first_min = std::min_element(
        f.begin(), f.end(), [k](const auto& a, const auto& b) { return a[k] < b[k]; });
    extremes.push_back(*first_min);
  }
  std::vector<double> w = solve_for_unit_rhs(extremes);
  if (w.empty()) w.assign(m, 1.0);  // fallback plane Σ f_i = 1
  double norm2 = 0.0;
  for (double wk : w) norm2 += wk * wk;
  const double norm = std::sqrt(norm2);
  Knee best{0, -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < f.size(); ++i) {
    double wx = 0.0;
    for (std::size_t k = 0; k < m; ++k) wx += w[k] * f[i][k];
    const double distance = (1.0 - wx) / norm;  // the ideal point 0 has w·0 = 0 < 1
    if (distance > best.distance) best = {i, distance};
  }
  return best;
}

double hypervolume(const Points& points, const std::vector<double>& reference) {
  const std::size_t m = reference.size();
  if (m != 2 && m != 3) {
    throw std::invalid_argument("hypervolume: exact for 2 or 3 objectives, the reference has " +
                                std::to_string(m));
  }
  if (!all_finite(reference)) throw std::invalid_argument("hypervolume: non-finite reference");
  if (!points.empty() && objective_count(points, "hypervolume") != m) {
    throw std::invalid_argument("hypervolume: points of " + std::to_string(points.front().size()) +
                                " objectives, a reference of " + std::to_string(m));
  }
  Points inside;
  for (const auto& p : points) {
    bool in = all_finite(p);
    for (std::size_t k = 0; k < m && in; ++k) in = p[k] < reference[k];
    if (in) inside.push_back(p);
  }
  if (m == 3) return volume_3d(std::move(inside), reference);
  std::vector<Pair> pairs;
  for (const auto& p : inside) pairs.emplace_back(p[0], p[1]);
  std::sort(pairs.begin(), pairs.end());
  return area_2d(pairs, reference[0], reference[1]);
}

std::vector<double> reference_point(const Points& points, double margin) {
  const std::size_t m = objective_count(points, "reference_point");
  if (points.empty()) throw std::invalid_argument("reference_point: no point");
  if (!(margin >= 0.0) || !std::isfinite(margin)) {
    throw std::invalid_argument("reference_point: the margin must be finite and >= 0");
  }
  require_finite(points, "reference_point");
  std::vector<double> ref(m);
  for (std::size_t k = 0; k < m; ++k) {
    double lo = points.front()[k], hi = lo;
    for (const auto& p : points) {
      lo = std::min(lo, p[k]);
      hi = std::max(hi, p[k]);
    }
    const double scale = hi > lo ? hi - lo : std::max(std::abs(hi), 1.0);
    ref[k] = hi + margin * scale;
  }
  return ref;
}

double igd(const Points& front, const Points& reference) {
  if (front.empty() || reference.empty()) {
    throw std::invalid_argument("igd: the front and the reference need at least one point");
  }
  const std::size_t m = objective_count(front, "igd (front)");
  if (objective_count(reference, "igd (reference)") != m) {
    throw std::invalid_argument("igd: front points have " + std::to_string(m) +
                                " objectives, reference points " +
                                std::to_string(reference.front().size()));
  }
  require_finite(front, "igd (front)");
  require_finite(reference, "igd (reference)");
  double sum = 0.0;
  for (const auto& r : reference) {
    double nearest2 = std::numeric_limits<double>::infinity();
    for (const auto& p : front) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < m; ++k) d2 += (p[k] - r[k]) * (p[k] - r[k]);
      nearest2 = std::min(nearest2, d2);
    }
    sum += std::sqrt(nearest2);
  }
  return sum / static_cast<double>(reference.size());
}

}  // namespace bladesail::optim
