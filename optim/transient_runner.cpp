#include "optim/transient_runner.hpp"

#include <memory>
#include <sstream>

#include "analysis/input_cache.hpp"
#include "analysis/simulate.hpp"

namespace bladesail::optim {

namespace {

using nlohmann::json;

void add_hashes(json& deps, const std::vector<SourceFile>& files) {
  for (const SourceFile& f : files) deps[f.path] = f.hash;
}

CaseRun run_transient(const analysis::TransientInputs& in) {
  const analysis::Result r = analysis::simulate(*in.prepared, in.rotor, in.c, in.solver);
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
  // Shared by every evaluation of the study, from every thread.
  auto cache = std::make_shared<analysis::InputCache>();
  return [rotor_dir, case_dir, label, cache](const json& rotor_doc, const json& doc) {
    auto in = std::make_shared<analysis::TransientInputs>(
        analysis::build_transient(rotor_doc, rotor_dir, doc, case_dir, label, *cache));
    in->solver.threads = 1;
    PreparedCase prepared;
    prepared.dependencies = json::object();
    add_hashes(prepared.dependencies, in->rotor.source_files);
    if (in->c.airfoil) add_hashes(prepared.dependencies, in->c.airfoil->source_files);
    add_hashes(prepared.dependencies, in->c.operation.source_files);
    add_hashes(prepared.dependencies, in->environment.source_files);
    prepared.run = [in] { return run_transient(*in); };
    return prepared;
  };
}

}  // namespace bladesail::optim
