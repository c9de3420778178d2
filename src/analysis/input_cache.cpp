#include "analysis/input_cache.hpp"

#include "environment/environment_loader.hpp"
#include "rotor/rotor.hpp"

namespace bladesail::analysis {

namespace {

/// The cache key of a file: absolute and lexically normal (no disk access).
std::string resolved(const std::filesystem::path& file) {
  return std::filesystem::absolute(file).lexically_normal().string();
}

}  // namespace

std::shared_ptr<const aero::Airfoil> InputCache::airfoil(const std::filesystem::path& file) {
  return airfoils_.get(resolved(file), [&] {
    return std::make_shared<const aero::Airfoil>(aero::load_airfoil(file));
  });
}

std::shared_ptr<const environment::AirwakeDataSet> InputCache::airwake(
    const std::filesystem::path& file) {
  return airwakes_.get(resolved(file), [&] {
    return std::make_shared<const environment::AirwakeDataSet>(
        environment::read_airwake_file(file));
  });
}

std::shared_ptr<const CsvTable> InputCache::table(const std::filesystem::path& file) {
  return tables_.get(resolved(file),
                     [&] { return std::make_shared<const CsvTable>(CsvTable::read(file)); });
}

DataReaders InputCache::readers() {
  DataReaders r;
  r.airfoil = [this](const std::filesystem::path& f) { return airfoil(f); };
  r.environment.airwake = [this](const std::filesystem::path& f) { return airwake(f); };
  r.environment.table = [this](const std::filesystem::path& f) { return table(f); };
  r.profiles = r.environment.table;
  return r;
}

std::size_t InputCache::file_reads() const {
  return airfoils_.builds() + airwakes_.builds() + tables_.builds();
}

std::size_t InputCache::file_hits() const {
  return airfoils_.hits() + airwakes_.hits() + tables_.hits();
}

TransientInputs build_transient(const nlohmann::json& completed_rotor,
                                const std::filesystem::path& rotor_base_dir,
                                const nlohmann::json& completed_case,
                                const std::filesystem::path& case_base_dir,
                                const std::string& file_label, InputCache& cache) {
  TransientInputs out;
  out.rotor = rotor::rotor_from_json(completed_rotor, rotor_base_dir);
  CaseInputs parts =
      case_inputs_from_json(completed_case, case_base_dir, file_label, out.rotor, cache.readers());
  out.c = std::move(parts.c);
  out.solver = parts.solver;
  out.environment = std::move(parts.environment);
  out.warnings = std::move(parts.warnings);
  out.prepared = cache.preparations().get(out.rotor, out.c, out.solver);
  return out;
}

}  // namespace bladesail::analysis
