// Pareto-front mathematics for multi-objective studies: dominance, the
// non-dominated subset, the knee of a front, the exact hypervolume, a default
// hypervolume reference point and the inverted generational distance.
//
// Conventions:
//  * every objective is MINIMIZED; a point is a vector of m objective values,
//    all points of one call have the same m (else std::invalid_argument);
//  * a point with a non-finite objective (NaN, ±inf) is left out: it is never
//    non-dominated, hides no other point and adds nothing to a hypervolume;
//  * knee: objectives are normalized to [0, 1] by the front's own min and max
//    (an objective of zero range maps to 0); the knee is the point farthest
//    from the hyperplane through the m extreme points (each the first
//    minimizer of one objective), distance signed positive toward the ideal
//    point 0; when the extremes do not span a hyperplane (affinely dependent,
//    or the plane passes through 0) the plane Σ f_i = 1 is used instead;
//  * hypervolume: the Lebesgue measure of ∪ [p, ref] over the points; only
//    the part inside the reference box counts, so a point with p_i >= ref_i
//    for some i adds nothing; exact for m = 2 (sort and sweep, O(n log n))
//    and m = 3 (sweep over f3 with the 2-D area of each slab, O(n²)); other
//    m are refused (std::invalid_argument);
//  * dominance, the non-dominated subset, the knee and the IGD work for any
//    m >= 1 (the knee for m >= 2).
#pragma once

#include <cstddef>
#include <vector>

namespace bladesail::optim {

/// a dominates b: a_i <= b_i for all i and a_j < b_j for some j (so no point
/// dominates itself; a NaN entry makes a_i <= b_i false, so a point with a NaN
/// neither dominates nor is dominated). Throws std::invalid_argument when the
/// sizes differ.
bool dominates(const std::vector<double>& a, const std::vector<double>& b);

/// Indices of the non-dominated points, in input order; of exact duplicates
/// only the first is kept; points with a non-finite objective are never kept.
std::vector<std::size_t> nondominated(const std::vector<std::vector<double>>& points);

/// The knee of a front: its index and its distance from the extremes'
/// hyperplane in normalized objectives (positive toward the ideal point).
struct Knee {
  std::size_t index = 0;
  double distance = 0.0;
};

/// The knee of `front` (mutually non-dominated, finite points, size >= 1,
/// m >= 2; a dominated point is refused with std::invalid_argument). Ties go
/// to the first point. A front of one or two points has no interior point:
/// the result is {0, 0.0} (for m = 2 and two points both distances are 0).
Knee knee_point(const std::vector<std::vector<double>>& front);

/// Exact hypervolume of `points` bounded by `reference` (m = 2 or 3, finite
/// reference); 0 for no point.
double hypervolume(const std::vector<std::vector<double>>& points,
                   const std::vector<double>& reference);

/// A default hypervolume reference: per objective, the max over `points` plus
/// `margin` times that objective's range (range 0: plus margin *
/// max(|value|, 1)), so that every point lies strictly inside when margin > 0.
/// Throws for no point, a non-finite value or a negative margin.
std::vector<double> reference_point(const std::vector<std::vector<double>>& points,
                                    double margin = 0.1);

/// Inverted generational distance: the mean over the `reference` points of
/// the Euclidean distance to the nearest point of `front` (both non-empty).
double igd(const std::vector<std::vector<double>>& front,
           const std::vector<std::vector<double>>& reference);

}  // namespace bladesail::optim
