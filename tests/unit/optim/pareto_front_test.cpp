// Pareto-front mathematics (optim/pareto_front.hpp) against hand-made sets,
// analytic knees and hypervolumes (with the sampling error bounded), an
// independent brute-force hypervolume and invariances.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "optim/pareto_front.hpp"

namespace bladesail::optim {
namespace {

using Points = std::vector<std::vector<double>>;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
const double kPi = std::acos(-1.0);

TEST(ParetoDominance, NeedsNoWorseEverywhereAndBetterSomewhere) {
  EXPECT_TRUE(dominates({1, 2}, {1, 3}));
  EXPECT_FALSE(dominates({1, 3}, {1, 2}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));  // equal points: neither
  EXPECT_FALSE(dominates({1, 3}, {2, 2}));  // a trade-off: neither way
  EXPECT_FALSE(dominates({2, 2}, {1, 3}));
  EXPECT_TRUE(dominates({0, 0, 0}, {0, 0, 1e-300}));
  EXPECT_FALSE(dominates({kNaN, 0}, {1, 1}));
  EXPECT_FALSE(dominates({0, 0}, {kNaN, 1}));
  EXPECT_THROW(dominates({1, 2}, {1, 2, 3}), std::invalid_argument);
}

TEST(ParetoNondominated, DropsDominatedPointsAndLaterDuplicates) {
  // (3,4) is dominated by (2,3), (5,5) by everything, index 4 repeats index 1.
  EXPECT_EQ(nondominated({{1, 5}, {2, 3}, {3, 4}, {4, 1}, {2, 3}, {5, 5}}),
            (std::vector<std::size_t>{0, 1, 3}));
  // 3-D: (1,1,2) is dominated by (1,1,1); index 5 repeats index 1.
  EXPECT_EQ(nondominated({{1, 1, 1}, {0, 2, 2}, {2, 0, 2}, {2, 2, 0}, {1, 1, 2}, {0, 2, 2}}),
            (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(ParetoNondominated, LeavesOutNonFinitePointsWhichHideNothing) {
  EXPECT_EQ(nondominated({{kNaN, 0}, {1, 1}, {0, 2}}), (std::vector<std::size_t>{1, 2}));
  // (-inf, 0) would dominate (1, 1) were it a candidate.
  EXPECT_EQ(nondominated({{-kInf, 0}, {1, 1}}), (std::vector<std::size_t>{1}));
}

TEST(ParetoNondominated, DegenerateSets) {
  EXPECT_EQ(nondominated({{2, 2}, {2, 2}, {2, 2}}), (std::vector<std::size_t>{0}));
  EXPECT_EQ(nondominated({{7, -1}}), (std::vector<std::size_t>{0}));
  EXPECT_TRUE(nondominated({}).empty());
  EXPECT_THROW(nondominated({{1, 2}, {1}}), std::invalid_argument);
}

TEST(ParetoKnee, ThreePointFrontAndItsAffineImage) {
  // Already normalized; extremes (0,1) and (1,0), line f1 + f2 = 1, distance
  // (1 - f1 - f2)/√2 = 0.5/√2 for (0.2, 0.3), 0 for the extremes.
  const Knee k = knee_point({{0, 1}, {0.2, 0.3}, {1, 0}});
  EXPECT_EQ(k.index, 1u);
  EXPECT_NEAR(k.distance, 0.5 / std::sqrt(2.0), 1e-15);
  // f1' = 5 + 8 f1, f2' = -5 + 10 f2, reordered: normalization undoes the map.
  const Knee scaled = knee_point({{13, -5}, {5, 5}, {6.6, -2}});
  EXPECT_EQ(scaled.index, 2u);
  EXPECT_NEAR(scaled.distance, 0.5 / std::sqrt(2.0), 1e-14);
}

TEST(ParetoKnee, SymmetricConvexFrontHasItsKneeAtAQuarter) {
  // √f1 + √f2 = 1, i.e. f2 = (1 - √f1)², from (0,1) to (1,0): the line is
  // f1 + f2 = 1 and the distance (1 - f1 - f2)/√2 = (2√f1 - 2 f1)/√2, whose
  // derivative 1/√f1 - 2 vanishes at f1 = 1/4 (f2 = 1/4, distance √2/4).
  // The objectives go through an affine map first, undone by normalization.
  const int n = 400;
  Points front;
  for (int i = 0; i <= n; ++i) {
    const double f1 = static_cast<double>(i) / n, f2 = std::pow(1.0 - std::sqrt(f1), 2);
    front.push_back({3.0 + 2.0 * f1, 10.0 * f2 - 5.0});
  }
  const Knee k = knee_point(front);
  EXPECT_EQ(k.index, static_cast<std::size_t>(n / 4));
  EXPECT_NEAR(k.distance, std::sqrt(2.0) / 4.0, 1e-12);
}

/// Unit-sphere octant directions (i, j, k)/|(i, j, k)| with i + j + k = n.
Points sphere_directions(int n) {
  Points s;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double k = n - i - j, r = std::sqrt(double(i) * i + double(j) * j + k * k);
      s.push_back({i / r, j / r, k / r});
    }
  }
  return s;
}

TEST(ParetoKnee, ConvexSphericalFrontInThreeObjectives) {
  // f = 1 - s for s on the unit-sphere octant (the octant of the sphere about
  // (1,1,1) nearest the ideal point): each f_i spans [0, 1], so normalizing
  // changes nothing. The extremes are (0,1,1), (1,0,1), (1,1,0) (s a vertex),
  // their plane Σ f = 2, i.e. w = (½,½,½), |w| = √3/2, and the distance
  // (1 - Σf/2)/(√3/2) = (Σs - 1)/√3 is largest at s = (1,1,1)/√3:
  // (√3 - 1)/√3 = 1 - 1/√3 at f = (1 - 1/√3)(1,1,1). (The octant f = s itself
  // is concave; see the next test.)
  const int n = 30;  // divisible by 3: the knee direction is sampled
  Points front;
  for (const auto& s : sphere_directions(n)) front.push_back({1 - s[0], 1 - s[1], 1 - s[2]});
  const Knee k = knee_point(front);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(front[k.index][i], 1.0 - 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(k.distance, 1.0 - 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(ParetoKnee, ConcaveFrontHasNothingOnTheIdealSide) {
  // s on the octant: Σ s_i >= Σ s_i² = 1 with equality only at the vertices,
  // so no point is on the ideal side of Σ f = 1 (here the extremes are two
  // first-minimizers (0,0,1) and (0,1,0), dependent: the fallback plane);
  // the best distance is 0, at the first vertex, sample 0 = (0,0,1).
  const Knee k = knee_point(sphere_directions(12));
  EXPECT_EQ(k.index, 0u);
  EXPECT_DOUBLE_EQ(k.distance, 0.0);
}

TEST(ParetoKnee, DependentExtremesUseThePlaneSumOne) {
  // (0,0,1) minimizes f1 and f2: extremes (0,0,1), (0,0,1), (1,1,0) span no
  // plane; Σ f = 1 gives (1 - 0.7)/√3 for (0.2,0.2,0.3), 0 and -1/√3 else.
  const Knee k = knee_point({{0, 0, 1}, {1, 1, 0}, {0.2, 0.2, 0.3}});
  EXPECT_EQ(k.index, 2u);
  EXPECT_NEAR(k.distance, 0.3 / std::sqrt(3.0), 1e-15);
  // A constant third objective normalizes to 0, making the extremes
  // (0,1,0), (1,0,0), (0,1,0) dependent too: (1 - 0.5)/√3.
  const Knee flat = knee_point({{0, 1, 5}, {0.2, 0.3, 5}, {1, 0, 5}});
  EXPECT_EQ(flat.index, 1u);
  EXPECT_NEAR(flat.distance, 0.5 / std::sqrt(3.0), 1e-15);
}

TEST(ParetoKnee, FourObjectivesUseTheHyperplaneThroughTheExtremes) {
  // Extremes: the points with one 0 and three 1; hyperplane Σ f = 3, so the
  // distance is (3 - Σf)/2: 1/2 for the centre (½,½,½,½).
  const Knee k =
      knee_point({{0, 1, 1, 1}, {1, 0, 1, 1}, {1, 1, 0, 1}, {1, 1, 1, 0}, {0.5, 0.5, 0.5, 0.5}});
  EXPECT_EQ(k.index, 4u);
  EXPECT_NEAR(k.distance, 0.5, 1e-15);
}

TEST(ParetoKnee, SmallFrontsAndBadInput) {
  const Knee one = knee_point({{3, 4, 5}});
  EXPECT_EQ(one.index, 0u);
  EXPECT_EQ(one.distance, 0.0);
  const Knee two = knee_point({{0, 1}, {1, 0}});
  EXPECT_EQ(two.index, 0u);
  EXPECT_EQ(two.distance, 0.0);
  EXPECT_THROW(knee_point({}), std::invalid_argument);
  EXPECT_THROW(knee_point({{1}, {2}}), std::invalid_argument);                    // m = 1
  EXPECT_THROW(knee_point({{0, 1}, {0.5, 0.5}, {1, 1}}), std::invalid_argument);  // dominated
  EXPECT_THROW(knee_point({{0, 1}, {kNaN, 0.5}, {1, 0}}), std::invalid_argument);
  EXPECT_THROW(knee_point({{0, 1}, {1, 0, 2}}), std::invalid_argument);
}

TEST(ParetoHypervolume, TwoObjectivesByHand) {
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}}, {3, 5}), 2.0 * 3.0);
  // Boxes 3·1 and 2·3 overlap in [2,4]×[3,4] (area 2): 3 + 6 - 2.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 3}, {2, 1}}, {4, 4}), 7.0);
  // Outside or on the reference's boundary, dominated, repeated, NaN: nothing.
  EXPECT_DOUBLE_EQ(
      hypervolume({{1, 3}, {5, 0}, {4, 0}, {0, 4}, {3, 3}, {2, 1}, {1, 3}, {kNaN, 0}}, {4, 4}),
      7.0);
  EXPECT_DOUBLE_EQ(hypervolume({{5, 5}}, {4, 4}), 0.0);
  EXPECT_DOUBLE_EQ(hypervolume({}, {4, 4}), 0.0);
}

TEST(ParetoHypervolume, ThreeObjectivesByInclusionExclusion) {
  EXPECT_DOUBLE_EQ(hypervolume({{1, 1, 1}}, {2, 3, 4}), 1.0 * 2.0 * 3.0);
  // 2 + 2 - [1,2]³.
  EXPECT_DOUBLE_EQ(hypervolume({{0, 1, 1}, {1, 0, 1}}, {2, 2, 2}), 3.0);
  // Three boxes of 3, each pair and all three meeting in [2,3]³: 9 - 3 + 1.
  EXPECT_DOUBLE_EQ(hypervolume({{0, 2, 2}, {2, 0, 2}, {2, 2, 0}}, {3, 3, 3}), 7.0);
  // Volumes 6, 4, 9; pairwise meets at (2,2,1), (1,2,2), (2,1,2): 2 each;
  // triple (2,2,2): 1. 19 - 6 + 1 = 14; (1,1,3) and (4,0,0) add nothing.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2, 0}, {2, 1, 1}, {0, 0, 2}, {1, 1, 3}, {4, 0, 0}}, {3, 3, 3}),
                   14.0);
}

TEST(ParetoHypervolume, SampledZdt1FrontConvergesToTwoThirds) {
  // f2 = 1 - √f1, reference (1,1): HV = ∫₀¹ (1 - f2) df1 = ∫₀¹ √f1 df1 = 2/3.
  // Samples f1 = k/n: over [k/n, (k+1)/n) the best f2 is that of k/n, so the
  // sampled HV is the left Riemann sum (1/n) Σ_{k<n} √(k/n), below the
  // integral of the increasing √ by at most (√1 - √0)/n = 1/n.
  const int n = 1000;
  Points front;
  double left_sum = 0.0;
  for (int k = n; k >= 0; --k) {  // any order
    const double f1 = static_cast<double>(k) / n;
    front.push_back({f1, 1.0 - std::sqrt(f1)});
    if (k < n) left_sum += std::sqrt(f1) / n;
  }
  const double hv = hypervolume(front, {1, 1});
  EXPECT_NEAR(hv, left_sum, 1e-12);
  EXPECT_GT(2.0 / 3.0 - hv, 0.0);
  EXPECT_LE(2.0 / 3.0 - hv, 1.0 / n);
}

TEST(ParetoHypervolume, GridOfASaddleFrontHasAClosedForm) {
  // f3 = 1 - f1 f2 on f1, f2 ∈ {0, 1/n, ..., 1}, reference (1,1,1): over the
  // cell [i/n, (i+1)/n) × [j/n, (j+1)/n) the best f3 is 1 - (i/n)(j/n), so
  // HV = Σ_{i,j<n} n⁻² (i/n)(j/n) = ((n - 1)/(2n))² (→ ∫∫ f1 f2 = 1/4).
  const int n = 50;
  Points points;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double f1 = static_cast<double>(i) / n, f2 = static_cast<double>(j) / n;
      points.push_back({f1, f2, 1.0 - f1 * f2});
    }
  }
  EXPECT_NEAR(hypervolume(points, {1, 1, 1}), std::pow((n - 1.0) / (2.0 * n), 2), 1e-12);
}

/// The unit-sphere octant at polar and azimuth angles on a grid of step π/(2n).
Points sphere_octant(int n) {
  const double h = kPi / (2.0 * n);
  Points s;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      s.push_back(
          {std::sin(i * h) * std::cos(j * h), std::sin(i * h) * std::sin(j * h), std::cos(i * h)});
    }
  }
  return s;
}

TEST(ParetoHypervolume, SampledSphereOctantConvergesToOneMinusPiOverSix) {
  // With reference (1,1,1), x in the unit cube is dominated by the octant iff
  // |x| >= 1 (x >= q on the sphere gives |x| >= 1; |x| >= 1 gives x >= x/|x|):
  // HV = 1 - π/6. Samples lose volume only: HV_n <= 1 - π/6. Bound: each
  // coordinate of s(θ, φ) has |∂θ| + |∂φ| <= 1 (Cauchy-Schwarz), so every
  // octant point q has a sample p (angles within h/2 = π/(4n)) with
  // p <= q + δ1, δ = π/(4n). So x is covered when x - δ1 is in the true set
  // D (x - δ1 >= q >= p - δ1), and the uncovered part of D lies in
  // D \ (D + δ1) = D minus the image of D ∩ [0, 1 - δ]³ (D is an up-set of the
  // cube): HV - HV_n <= vol(cube \ [0, 1 - δ]³) = 1 - (1 - δ)³.
  const int n = 60;
  const double hv = hypervolume(sphere_octant(n), {1, 1, 1});
  const double exact = 1.0 - kPi / 6.0, delta = kPi / (4.0 * n);
  EXPECT_GT(exact - hv, 0.0);
  EXPECT_LE(exact - hv, 1.0 - std::pow(1.0 - delta, 3));
  // The n = 30 grid is a subset of the n = 60 grid: adding points never loses
  // volume.
  EXPECT_LE(hypervolume(sphere_octant(30), {1, 1, 1}), hv);
}

/// Independent exact hypervolume: cut the box at every coordinate and count
/// the cells whose centre some point (strictly inside the reference) covers.
double brute_force_hypervolume(const Points& points, const std::vector<double>& ref) {
  const std::size_t m = ref.size();
  std::vector<std::vector<double>> cuts(m);
  Points inside;
  for (const auto& p : points) {
    bool in = true;
    for (std::size_t k = 0; k < m; ++k) in = in && p[k] < ref[k];
    if (in) inside.push_back(p);
  }
  for (std::size_t k = 0; k < m; ++k) {
    for (const auto& p : inside) cuts[k].push_back(p[k]);
    cuts[k].push_back(ref[k]);
    std::sort(cuts[k].begin(), cuts[k].end());
    cuts[k].erase(std::unique(cuts[k].begin(), cuts[k].end()), cuts[k].end());
  }
  if (inside.empty()) return 0.0;  // else every axis has >= 2 cuts
  double volume = 0.0;
  std::vector<std::size_t> cell(m, 0);
  while (true) {
    std::vector<double> centre(m);
    double cell_volume = 1.0;
    for (std::size_t k = 0; k < m; ++k) {
      centre[k] = 0.5 * (cuts[k][cell[k]] + cuts[k][cell[k] + 1]);
      cell_volume *= cuts[k][cell[k] + 1] - cuts[k][cell[k]];
    }
    const bool covered = std::any_of(inside.begin(), inside.end(), [&](const auto& p) {
      for (std::size_t k = 0; k < m; ++k) {
        if (p[k] > centre[k]) return false;
      }
      return true;
    });
    if (covered) volume += cell_volume;
    std::size_t k = 0;  // the next cell, odometer style
    while (k < m && ++cell[k] + 1 == cuts[k].size()) cell[k++] = 0;
    if (k == m) break;
  }
  return volume;
}

/// Points with coordinates on the grid {0, 0.1, ..., 1.2}: many ties, repeats
/// and points beyond the reference (1, ..., 1).
Points random_grid_points(std::size_t count, std::size_t m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> tenth(0, 12);
  Points p(count, std::vector<double>(m));
  for (auto& x : p) {
    for (double& v : x) v = tenth(rng) / 10.0;
  }
  return p;
}

TEST(ParetoHypervolume, AgreesWithABruteForceCellCount) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    for (std::size_t m : {2u, 3u}) {
      const Points p = random_grid_points(m == 2 ? 40 : 25, m, seed);
      const std::vector<double> ref(m, 1.0);
      EXPECT_NEAR(hypervolume(p, ref), brute_force_hypervolume(p, ref), 1e-12)
          << "seed " << seed << ", m " << m;
    }
  }
}

TEST(ParetoHypervolume, InvariantUnderPermutingPointsAndObjectives) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points p(60, std::vector<double>(3));
  for (auto& x : p) {
    for (double& v : x) v = u(rng);
  }
  const std::vector<double> ref{1.0, 1.1, 1.2};
  const double hv = hypervolume(p, ref);
  EXPECT_GT(hv, 0.0);
  Points shuffled = p;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  EXPECT_NEAR(hypervolume(shuffled, ref), hv, 1e-13);
  // The sweep runs over the last objective: rotate which one that is.
  Points rotated;
  for (const auto& x : p) rotated.push_back({x[2], x[0], x[1]});
  EXPECT_NEAR(hypervolume(rotated, {ref[2], ref[0], ref[1]}), hv, 1e-13);
}

TEST(ParetoHypervolume, RefusesWhatItCannotMeasure) {
  EXPECT_THROW(hypervolume({{1, 2, 3, 4}}, {5, 5, 5, 5}), std::invalid_argument);
  EXPECT_THROW(hypervolume({{1}}, {5}), std::invalid_argument);
  EXPECT_THROW(hypervolume({{1, 2, 3}}, {5, 5}), std::invalid_argument);
  EXPECT_THROW(hypervolume({{1, 2}, {1, 2, 3}}, {5, 5}), std::invalid_argument);
  EXPECT_THROW(hypervolume({{1, 2}}, {kNaN, 5}), std::invalid_argument);
}

TEST(ParetoReferencePoint, MaxPlusMarginTimesRange) {
  // Objective 0: max 3, range 2 -> 3.2; 1: constant 5 -> 5 + 0.1·5; 2:
  // constant 0.2 -> 0.2 + 0.1·1; 3: constant -4 -> -4 + 0.1·4.
  const std::vector<double> ref =
      reference_point({{1, 5, 0.2, -4}, {3, 5, 0.2, -4}, {2, 5, 0.2, -4}});
  ASSERT_EQ(ref.size(), 4u);
  EXPECT_DOUBLE_EQ(ref[0], 3.2);
  EXPECT_DOUBLE_EQ(ref[1], 5.5);
  EXPECT_DOUBLE_EQ(ref[2], 0.3);
  EXPECT_DOUBLE_EQ(ref[3], -3.6);
  EXPECT_EQ(reference_point({{1, 4}, {3, 2}}, 0.0), (std::vector<double>{3, 4}));
  EXPECT_EQ(reference_point({{1, 4}, {3, 2}}, 0.5), (std::vector<double>{4, 5}));
  EXPECT_THROW(reference_point({}), std::invalid_argument);
  EXPECT_THROW(reference_point({{1, 4}}, -0.1), std::invalid_argument);
  EXPECT_THROW(reference_point({{1, kInf}}), std::invalid_argument);
}

TEST(ParetoIgd, MeanDistanceToTheNearestFrontPoint) {
  const Points front{{0, 1}, {0.5, 0.5}, {1, 0}};
  EXPECT_DOUBLE_EQ(igd(front, front), 0.0);
  // Points 0.707 apart, shifted by |v| = 0.1√2 < 0.707/2: each point's own
  // copy is its nearest, so every distance is |v|.
  Points shifted;
  for (const auto& p : front) shifted.push_back({p[0] + 0.1, p[1] + 0.1});
  EXPECT_NEAR(igd(shifted, front), 0.1 * std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(igd({{0, 0}}, {{3, 4}, {0, 1}}), (5.0 + 1.0) / 2.0);
  EXPECT_DOUBLE_EQ(igd({{0, 0}, {10, 10}}, {{3, 4}}), 5.0);  // the nearest, not the mean
  EXPECT_THROW(igd({}, front), std::invalid_argument);
  EXPECT_THROW(igd(front, {}), std::invalid_argument);
  EXPECT_THROW(igd({{0, 0, 0}}, front), std::invalid_argument);
}

}  // namespace
}  // namespace bladesail::optim
