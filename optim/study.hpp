// The immutable definition of a design study, as everything else of the study
// engine (evaluator, drivers, recorder, outputs) sees it: the base rotor and
// case documents, the design variables and where they write, the linear
// constraints between them, the expanded case matrix, the objective and
// metric constraints, the driver and the failure policy.
//
// load_study() reads a study file, completes it and its base documents with
// their schemas' defaults, and checks at load time everything that can be
// checked without running a transient: every target pointer resolves to a
// number of its base document (and of every expanded case), every bound lies
// within the target's schema range, every expanded case validates. Each
// problem is an InputError naming the study file and a JSON pointer into it.
//
// A design point (patch()) is the base documents with every target set to
// factor × x_i, validated by the same schemas as files; nothing is read from
// disk. Variables are in their own (target) units; drivers work on the
// scaled vector z_i = (x_i − lower_i) / scale_i (scaled(), unscaled()).
//
// Case ids, names and turbulence seeds are documented in docs/theory/study.md:
// the seed of a case depends only on the study seed and the case id, so every
// design point sees the same turbulence in a case (common random numbers).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bladesail::schema {
struct Node;
}

namespace bladesail::optim {

enum class Document { kRotor, kCase };

/// "rotor" or "case", as study files name the documents.
const char* document_name(Document d);

/// One value a design variable writes: document[pointer] = factor × x.
struct Target {
  Document document = Document::kRotor;
  std::string pointer;
  double factor = 1.0;
};

struct DesignVariable {
  std::string name;
  std::vector<Target> targets;
  double lower = 0.0, upper = 1.0;
  double initial = 0.5;  ///< The baseline design (default: the midpoint).
  double scale = 1.0;    ///< Default: upper − lower.
};

/// x[a] + gap ≤ x[b] between design variables a and b (indices).
struct LinearConstraint {
  std::size_t a = 0, b = 0;
  double gap = 0.0;
  /// x[a] + gap − x[b]: feasible when ≤ 0.
  double value(const std::vector<double>& x) const { return x.at(a) + gap - x.at(b); }
};

enum class Aggregate { kMax, kMean, kKs, kCvar, kEpigraph };

/// A case metric and its aggregate over the cases.
struct MetricAggregate {
  std::string metric;  ///< One of case_metrics() (optim/case_metrics.hpp).
  Aggregate aggregate = Aggregate::kMax;
  double rho = 0.0;              ///< kKs.
  double alpha = 0.0;            ///< kCvar.
  bool cvar_over_seeds = false;  ///< kCvar: per group of cases differing only in seed.
};

/// A further objective of a Pareto study: a metric aggregate, or the value of
/// a design variable (a cost such as the damper strength).
struct Objective {
  MetricAggregate of;                   ///< Unused when `variable` is set.
  std::optional<std::size_t> variable;  ///< Index of the design variable.
};

/// aggregate ≤ at_most, or aggregate ≤ times_baseline × the baseline design's aggregate.
struct MetricConstraint {
  MetricAggregate of;
  std::optional<double> at_most;
  std::optional<double> times_baseline;
};

struct DriverOptions {
  std::string algorithm;  ///< One of driver_algorithms() (optim/study_schema.hpp).
  long max_evaluations = 200;
  std::optional<double> max_wall_time_s;
  std::uint64_t seed = 1;  ///< The study seed (driver RNGs, turbulence seeds).
  /// The whole completed driver block (algorithm-specific options: ftol_rel,
  /// xtol_rel, local_algorithm, tol, fd_step_over_scale, levels, samples, step_over_scale).
  nlohmann::json options;
};

struct FailurePolicy {
  enum class Action { kAbort, kPenalize, kSkipCase, kRetry };
  Action action = Action::kAbort;
  std::optional<double> value;   ///< kPenalize, or kRetry then penalize.
  int retries = 0;               ///< kRetry.
  Action then = Action::kAbort;  ///< kRetry: after the last retry.
};

/// One case of the expanded matrix, before any design variable is applied.
struct StudyCase {
  std::string id;     ///< Stable: built from the matrix values (see docs/theory/study.md).
  std::string name;   ///< For people.
  std::string group;  ///< The id without its seed part (cases that differ only in seed).
  double weight = 1.0;
  std::uint64_t seed = 0;  ///< Turbulence seed: case_seed(study seed, id).
  /// The completed case document (base case with this case's settings, the
  /// study's rotor and solver; turbulence/seed set when it has turbulence).
  nlohmann::json document;
};

struct Study {
  std::string name;
  std::filesystem::path file;        ///< The study file as given.
  std::filesystem::path rotor_file;  ///< Absolute; the rotor document's paths are relative to it.
  std::filesystem::path case_file;   ///< Absolute; the case documents' paths are relative to it.
  nlohmann::json document;           ///< The completed study document.
  nlohmann::json rotor;              ///< The completed base rotor document.
  nlohmann::json base_case;          ///< The completed base case (study rotor and solver).
  std::vector<DesignVariable> variables;
  std::vector<LinearConstraint> constraints;
  std::vector<StudyCase> cases;  ///< expand_cases(*this), checked at load.
  MetricAggregate objective;     ///< A Pareto study's first objective.
  /// A Pareto study's further objectives (one or two); empty for one objective.
  std::vector<Objective> secondary_objectives;
  /// The hypervolume's reference point, when the study gives it.
  std::optional<std::vector<double>> hypervolume_reference;
  /// A Pareto study's SHOL file (absolute), when the study asks for the SHOL
  /// envelopes of its designs (optim/pareto_shol.hpp).
  std::optional<std::filesystem::path> pareto_shol;
  std::vector<MetricConstraint> metric_constraints;
  DriverOptions driver;
  FailurePolicy failure_policy;

  /// The initial (baseline) design, in variable units.
  std::vector<double> initial() const;
  /// Two or three objectives (a Pareto study).
  bool multi_objective() const { return !secondary_objectives.empty(); }
};

/// Reads, completes and checks a study file and its base documents; throws
/// InputError with every issue found (file, JSON pointer, what was expected).
Study load_study(const std::filesystem::path& file);

/// The case matrix and the extra cases, in the documented order, with ids,
/// names, weights, seeds and completed documents. Pure: the same study gives
/// the same cases. Throws InputError (at the study file) if a case does not
/// validate.
std::vector<StudyCase> expand_cases(const Study& study);

/// The turbulence seed of case `id` in a study of seed `study_seed`:
/// splitmix64(study_seed XOR fnv1a64(id)) >> 33, a non-negative 31-bit integer.
std::uint64_t case_seed(std::uint64_t study_seed, const std::string& id);

/// The documents of one design point.
struct DesignPoint {
  std::vector<double> x;              ///< In variable units.
  nlohmann::json rotor;               ///< The completed, patched rotor document.
  std::vector<nlohmann::json> cases;  ///< One per Study::cases, completed and patched.
};

/// The base documents with every target set to factor × x_i, validated by the
/// rotor and case schemas. Throws InputError (at the study file, pointing to
/// the design variable) if x has the wrong size or a value outside the bounds
/// or not finite, or if a patched document does not validate — the issue
/// names the variables that write into the offending part of the document.
DesignPoint patch(const Study& study, const std::vector<double>& x);

/// `doc`, a document of `document`'s kind (rotor or case), with every
/// relative path in it made absolute against `dir` (for the ready-to-run
/// files a study writes beside its results).
nlohmann::json with_absolute_paths(nlohmann::json doc, Document document,
                                   const std::filesystem::path& dir);
/// The same for a document described by `node` (e.g. a SHOL file).
nlohmann::json with_absolute_paths(nlohmann::json doc, const schema::Node& node,
                                   const std::filesystem::path& dir);

/// z_i = (x_i − lower_i) / scale_i: what a driver sees. Both throw
/// std::invalid_argument if the vector's size is not the number of variables.
std::vector<double> scaled(const Study& study, const std::vector<double>& x);
/// x_i = lower_i + scale_i z_i.
std::vector<double> unscaled(const Study& study, const std::vector<double>& z);

}  // namespace bladesail::optim
