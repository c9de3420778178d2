#include "optim/transient_runner.hpp"

#include <memory>
#include <sstream>

#include "analysis/simulate.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;

void add_hashes(json& deps, const std::vector<SourceFile>& files) {
  for (const SourceFile& f : files) deps[f.path] = f.hash;
}

CaseRun run_transient(const rotor::Rotor& rotor, const analysis::Case& c,
                      const analysis::SolverOptions& solver) {
  const analysis::Result r = analysis::simulate(rotor, c, solver);
  CaseRun run;
  run.ok = r.ok;
  run.metrics = r.metrics_json();
  if (!r.ok) {
    std::ostringstream why;
    why << r.failure << " (t = " << r.failure_time_s << " s)";
    run.failure = why.str();
  }
  return run;
}

}  // namespace

CaseRunner transient_runner(const Study& study) {
  const std::filesystem::path rotor_dir = study.rotor_file.parent_path();
  const std::filesystem::path case_dir = study.case_file.parent_path();
  const std::string label = study.file.string();
  return [rotor_dir, case_dir, label](const json& rotor_doc, const json& doc) {
    auto rotor = std::make_shared<const rotor::Rotor>(rotor::rotor_from_json(rotor_doc, rotor_dir));
    auto c =
        std::make_shared<analysis::Case>(analysis::case_from_json(doc, case_dir, label, *rotor));
    const environment::EnvironmentSpec spec =
        environment::environment_spec_from_case(doc, case_dir, label);
    c->environment = std::make_shared<const environment::ShipEnvironment>(
        spec.build(environment::wind_from_json(doc["wind"]), analysis::turning_of(*rotor),
                   rotor->hub.radius_m));
    c->history_rate_hz = doc["output"]["history_rate_hz"];
    analysis::SolverOptions solver = analysis::validated_solver(doc, label);
    solver.threads = 1;
    PreparedCase prepared;
    prepared.dependencies = json::object();
    add_hashes(prepared.dependencies, rotor->source_files);
    if (c->airfoil) add_hashes(prepared.dependencies, c->airfoil->source_files);
    add_hashes(prepared.dependencies, c->operation.source_files);
    add_hashes(prepared.dependencies, spec.source_files);
    prepared.run = [rotor, c, solver] { return run_transient(*rotor, *c, solver); };
    return prepared;
  };
}

}  // namespace bladesail::optim
