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
    case DriverTermination::kConverged: return "converged";
    case DriverTermination::kCompleted: return "completed";
    case DriverTermination::kMaxEvaluations: return "max_evaluations";
    case DriverTermination::kMaxWallTime: return "max_wall_time";
    case DriverTermination::kInterrupted: return "interrupted";
    case DriverTermination::kEvaluationFailed: return "evaluation_failed";
    case DriverTermination::kSolverFailure: return "solver_failure";
  }
  return "unknown";
}

void BestPoint::offer(const std::vector<double>& z, const PointValue& v) {
  if (!v.ok) return;
  bool better = !z_;
  if (!better) {
    const bool f_new = v.feasible(), f_old = value_.feasible();
    if (f_new != f_old) {
      better = f_new;
    } else if (f_new) {
      better = v.objective() < value_.objective();
    } else {
      better = v.max_violation() < value_.max_violation();
    }
  }
  if (better) {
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
