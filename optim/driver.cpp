#include "optim/driver.hpp"

#include <algorithm>
#include <stdexcept>

namespace bladesail::optim {

double PointValue::objective() const {
  if (!ok || terms.empty()) return std::numeric_limits<double>::infinity();
  return *std::max_element(terms.begin(), terms.end());
}

double PointValue::max_violation() const {
  double v = 0.0;
  for (double c : constraints) v = std::max(v, c);
  return v;
}

const char* termination_name(DriverTermination t) {
  switch (t) {
    case DriverTermination::kConverged:
      return "converged";
    case DriverTermination::kCompleted:
      return "completed";
    case DriverTermination::kMaxEvaluations:
      return "max_evaluations";
    case DriverTermination::kMaxWallTime:
      return "max_wall_time";
    case DriverTermination::kInterrupted:
      return "interrupted";
    case DriverTermination::kEvaluationFailed:
      return "evaluation_failed";
    case DriverTermination::kSolverFailure:
      return "solver_failure";
  }
  return "unknown";
}

bool better_point(const PointValue& candidate, const PointValue& incumbent) {
  if (!candidate.ok) return false;
  if (!incumbent.ok) return true;
  const bool f_new = candidate.feasible(), f_old = incumbent.feasible();
  if (f_new != f_old) return f_new;
  if (f_new) return candidate.objective() < incumbent.objective();
  return candidate.max_violation() < incumbent.max_violation();
}

void BestPoint::offer(const std::vector<double>& z, const PointValue& v) {
  if (v.ok && (!z_ || better_point(v, value_))) {
    z_ = z;
    value_ = v;
  }
}

DriverResult run_driver(const DriverProblem& problem, const DriverOptions& options) {
  const std::string& a = options.algorithm;
  if (a.rfind("nlopt_", 0) == 0) return run_nlopt(problem, options);
  if (a == "ipopt") return run_ipopt(problem, options);
  if (a.rfind("doe_", 0) == 0) return run_doe(problem, options);
  throw std::invalid_argument("unknown driver algorithm \"" + a + "\"");
}

}  // namespace bladesail::optim
