// NSGA-II through pagmo2 (the Pareto driver "pagmo_nsga2", optim/pareto_solve.hpp).
// pagmo's headers stay in this file.
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/generic.hpp>

#include "optim/pareto_solve.hpp"

namespace bladesail::optim {

namespace {

using Batch = std::vector<std::vector<double>>;

/// Why a batch ended the evolution (thrown through pagmo, caught around evolve()).
struct EvolutionStop {
  DriverTermination termination;
  std::string message;
};

/// What the pagmo problem needs of the study run.
struct Context {
  std::vector<double> lower, upper;
  std::size_t objectives = 2;
  std::function<Batch(const Batch&)>
      evaluate;  ///< z → penalized objectives; may throw EvolutionStop.
};

/// The pagmo user-defined problem: a view of the context (pagmo copies it).
struct StudyProblem {
  const Context* context = nullptr;

  pagmo::vector_double fitness(const pagmo::vector_double& z) const {
    return context->evaluate({z}).front();
  }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& flat) const {
    const std::size_t n = context->lower.size();
    Batch zs;
    for (std::size_t i = 0; i + n <= flat.size(); i += n) {
      zs.emplace_back(flat.begin() + static_cast<std::ptrdiff_t>(i),
                      flat.begin() + static_cast<std::ptrdiff_t>(i + n));
    }
    pagmo::vector_double out;
    for (const auto& f : context->evaluate(zs)) out.insert(out.end(), f.begin(), f.end());
    return out;
  }
  bool has_batch_fitness() const { return true; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {context->lower, context->upper};
  }
  pagmo::vector_double::size_type get_nobj() const { return context->objectives; }
  std::string get_name() const { return "bladesail design study"; }
};

/// The objectives NSGA-II ranks: infeasible designs raised by their violation.
std::vector<double> ranked_objectives(const StudySummary& s, std::size_t i) {
  std::vector<double> f = s.history[i].objectives;
  const double violation = s.values[i].max_violation();
  for (std::size_t k = 0; k < f.size(); ++k) {
    f[k] += 1000.0 * (1.0 + std::abs(s.history.front().objectives[k])) * violation;
  }
  return f;
}

unsigned seed32(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<unsigned>((z ^ (z >> 31)) >> 32);
}

}  // namespace

DriverResult run_nsga2(StudyRun& run, const DriverProblem& control,
                       std::vector<std::size_t>& population, long& generations) {
  const Study& study = run.study();
  StudySummary& s = run.summary();
  const nlohmann::json& o = study.driver.options;
  const DriverProblem shape = problem_shape(study);
  Context context{shape.lower, shape.upper, 1 + study.secondary_objectives.size(), {}};
  context.evaluate = [&](const Batch& zs) {
    if (control.should_stop && control.should_stop()) {
      throw EvolutionStop{control.stop_reason(), "stopped before a generation"};
    }
    Batch xs;
    for (const auto& z : zs) xs.push_back(design_of(study, z));
    s.driver_evaluations += static_cast<long>(xs.size());
    Batch out;
    for (std::size_t i : run.evaluate(xs)) {
      if (!s.values[i].ok)
        throw EvolutionStop{DriverTermination::kEvaluationFailed, s.values[i].failure};
      out.push_back(ranked_objectives(s, i));
    }
    return out;
  };
  DriverResult result{DriverTermination::kCompleted, "", std::nullopt, {}, 0};
  pagmo::problem prob{StudyProblem{&context}};
  std::optional<pagmo::population> pop;  // The last complete generation.
  try {
    // The baseline and population − 1 seeded random designs, one batch.
    const auto size = o.at("population").get<std::size_t>();
    std::mt19937 engine(seed32(study.driver.seed, 0));
    Batch initial{shape.initial};
    for (std::size_t k = 1; k < size; ++k) {
      initial.push_back(pagmo::random_decision_vector(prob, engine));
    }
    const Batch f = context.evaluate(initial);
    pop.emplace(prob, 0u, seed32(study.driver.seed, 1));
    for (std::size_t k = 0; k < size; ++k) pop->push_back(initial[k], f[k]);
    const double n = static_cast<double>(shape.lower.size());
    pagmo::nsga2 algorithm(
        1u, o.at("crossover_probability").get<double>(),
        o.at("crossover_distribution_index").get<double>(),
        o.contains("mutation_probability") ? o["mutation_probability"].get<double>() : 1.0 / n,
        o.at("mutation_distribution_index").get<double>(), seed32(study.driver.seed, 2));
    algorithm.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
    const long total = o.at("generations").get<long>();
    for (generations = 0; generations < total; ++generations) {
      if (control.should_stop && control.should_stop()) {
        throw EvolutionStop{control.stop_reason(),
                            "stopped after generation " + std::to_string(generations)};
      }
      pop = algorithm.evolve(*pop);
    }
    result.message = std::to_string(generations) + " generations of " + std::to_string(size);
  } catch (const EvolutionStop& stop) {
    result.termination = stop.termination;
    result.message = stop.message;
  }
  if (pop) {
    Batch xs;
    for (const auto& z : pop->get_x()) xs.push_back(design_of(study, z));
    population = run.evaluate(xs);  // Every one evaluated already: no new runs.
  }
  result.evaluations = s.driver_evaluations;
  return result;
}

}  // namespace bladesail::optim
