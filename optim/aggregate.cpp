#include "optim/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace bladesail::optim {

namespace {

double weighted_mean(const std::vector<CaseValue>& v) {
  double sw = 0.0, s = 0.0;
  for (const CaseValue& c : v) {
    sw += c.weight;
    s += c.weight * c.value;
  }
  return s / sw;
}

double ks(const std::vector<CaseValue>& v, double rho) {
  double g_max = v.front().value, sw = 0.0;
  for (const CaseValue& c : v) {
    g_max = std::max(g_max, c.value);
    sw += c.weight;
  }
  double s = 0.0;
  for (const CaseValue& c : v) s += c.weight / sw * std::exp(rho * (c.value - g_max));
  return g_max + std::log(s) / rho;
}

/// Mean of the worst (1 − alpha) of the weight: sort descending, take weight
/// until the tail is full (the last case with the part that fits).
double cvar(std::vector<CaseValue> v, double alpha) {
  std::stable_sort(v.begin(), v.end(),
                   [](const CaseValue& a, const CaseValue& b) { return a.value > b.value; });
  const double total = std::accumulate(v.begin(), v.end(), 0.0,
                                       [](double s, const CaseValue& c) { return s + c.weight; });
  const double tail = (1.0 - alpha) * total;
  if (tail <= 0.0) return v.front().value;
  double taken = 0.0, s = 0.0;
  for (const CaseValue& c : v) {
    const double w = std::min(c.weight, tail - taken);
    if (w <= 0.0) break;
    s += w * c.value;
    taken += w;
  }
  return s / taken;
}

}  // namespace

double aggregate(const MetricAggregate& a, const std::vector<CaseValue>& values) {
  if (values.empty()) throw std::invalid_argument("aggregate of no case");
  for (const CaseValue& c : values) {
    if (!(c.weight > 0.0)) throw std::invalid_argument("aggregate: case weight must be positive");
  }
  switch (a.aggregate) {
    case Aggregate::kMax: {
      double m = values.front().value;
      for (const CaseValue& c : values) m = std::max(m, c.value);
      return m;
    }
    case Aggregate::kMean:
      return weighted_mean(values);
    case Aggregate::kKs:
      return ks(values, a.rho);
    case Aggregate::kCvar: {
      if (!a.cvar_over_seeds) return cvar(values, a.alpha);
      std::map<std::string, std::vector<CaseValue>> groups;
      for (const CaseValue& c : values) groups[c.group].push_back(c);
      double worst = -std::numeric_limits<double>::infinity();
      for (const auto& [name, g] : groups) worst = std::max(worst, cvar(g, a.alpha));
      return worst;
    }
    case Aggregate::kEpigraph:
      break;
  }
  throw std::invalid_argument("the epigraph form has one term per case, not one aggregate");
}

const char* aggregate_name(Aggregate a) {
  switch (a) {
    case Aggregate::kMax:
      return "max";
    case Aggregate::kMean:
      return "mean";
    case Aggregate::kKs:
      return "ks";
    case Aggregate::kCvar:
      return "cvar";
    case Aggregate::kEpigraph:
      return "epigraph";
  }
  return "?";
}

}  // namespace bladesail::optim
