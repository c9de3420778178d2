// The inputs of a study's transients built from completed in-memory documents
// (a design point's patched rotor and case), reading every data file at most
// once per cache and preparing each distinct rotor once.
//
// What is cached, keyed by what (all values immutable, shared read-only by
// every thread through shared_ptr<const T>):
//  * airfoils (descriptor and its tables) by the descriptor's resolved path;
//  * airwake data sets (CSV or Tecplot grids) by resolved path;
//  * CSV tables (rotor speed profiles, turbulence spectra) by resolved path;
//  * rotor preparations (PreparedRotor) by preparation_key(): the completed
//    rotor document, the start collective and the solver's space, modes,
//    aerodynamic stations and modal reference speed (prepared_rotor.hpp);
//    at most `prepared_capacity` of them, least recently used forgotten first.
// Resolved path: absolute (against the working directory) and lexically
// normal; symbolic links are not followed, so two names of one file are read
// once each.
//
// What invalidates: nothing within a cache's lifetime: the data files are
// taken not to change during a study (each value keeps the content hash of
// the file it was read from, SourceFile, for provenance). A new study, or a
// changed file, takes a new cache. A failed read is not kept (the next
// request reads again).
// The file caches are not bounded: a study reads a handful of files.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aero/airfoil.hpp"
#include "analysis/once_cache.hpp"
#include "analysis/prepared_rotor.hpp"
#include "analysis/simulate.hpp"
#include "core/csv_table.hpp"
#include "environment/airwake_grid.hpp"

namespace bladesail::analysis {

/// Thread-safe: every member may be called from any thread at once.
class InputCache {
 public:
  explicit InputCache(std::size_t prepared_capacity = PreparationCache::kDefaultCapacity)
      : preparations_(prepared_capacity) {}

  /// The data file at `file`, read on the first request (InputError as the
  /// loaders throw it: naming the file, line or key).
  std::shared_ptr<const aero::Airfoil> airfoil(const std::filesystem::path& file);
  std::shared_ptr<const environment::AirwakeDataSet> airwake(const std::filesystem::path& file);
  std::shared_ptr<const CsvTable> table(const std::filesystem::path& file);

  /// Readers for the loaders (simulate.hpp) that go through this cache; valid
  /// while the cache lives.
  DataReaders readers();

  PreparationCache& preparations() { return preparations_; }

  /// Data files read from the disk so far, and requests served from memory.
  std::size_t file_reads() const;
  std::size_t file_hits() const;

 private:
  OnceCache<aero::Airfoil> airfoils_;
  OnceCache<environment::AirwakeDataSet> airwakes_;
  OnceCache<CsvTable> tables_;
  PreparationCache preparations_;
};

/// Everything one transient runs from: simulate(*prepared, rotor, c, solver).
struct TransientInputs {
  rotor::Rotor rotor;
  Case c;                                         ///< Environment built for the case's wind.
  SolverOptions solver;                           ///< Validated.
  std::shared_ptr<const PreparedRotor> prepared;  ///< Shared through the cache.
  environment::EnvironmentSpec environment;       ///< The data behind c.environment.
  std::vector<std::string> warnings;              ///< Work checks' caveats (work_limits.hpp).
};

/// Builds a transient from a completed rotor document (relative airfoil path
/// against `rotor_base_dir`) and a completed case document (relative data
/// paths against `case_base_dir`; its "rotor" key, a path in a case file, is
/// not read: the rotor is the document given), as load_case() does from
/// files, through `cache`. Throws InputError naming `file_label` and the JSON
/// pointer (or the data file that cannot be read), ComputationError if the
/// rotor's model or modes cannot be built.
TransientInputs build_transient(const nlohmann::json& completed_rotor,
                                const std::filesystem::path& rotor_base_dir,
                                const nlohmann::json& completed_case,
                                const std::filesystem::path& case_base_dir,
                                const std::string& file_label, InputCache& cache);

}  // namespace bladesail::analysis
