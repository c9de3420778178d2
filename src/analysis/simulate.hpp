// One engagement/disengagement transient: simulate() integrates every blade of
// the rotor along the case's rotor speed profile and returns the response
// metrics, the history and the solver statistics.
//
// simulate() is a pure function: no globals, no hidden caches, deterministic
// (blades are independent with a fixed hub and may run on several threads;
// results are bitwise the same at any thread count). Expensive derived data
// (the blade finite element model, the mode sets) are built once per call; a
// caller sweeping many cases on one rotor builds them once and shares them
// read-only (analysis/prepared_rotor.hpp), and a study reads each data file
// once (analysis/input_cache.hpp, through DataReaders).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aero/airfoil.hpp"
#include "analysis/metrics.hpp"
#include "analysis/provenance.hpp"
#include "control/gimbal_control_schema.hpp"
#include "core/csv_table.hpp"
#include "dynamics/event_driver.hpp"
#include "environment/environment_loader.hpp"
#include "operation/operation_loader.hpp"
#include "rotor/rotor.hpp"

namespace bladesail::analysis {

enum class AeroModel { kNone, kQuasiSteady, kLeishmanBeddoes };
enum class SolutionSpace { kFull, kModal, kModalSwapping };

/// Solver settings (the case's "solver" block; defaults documented there).
struct SolverOptions {
  SolutionSpace space = SolutionSpace::kModal;
  dynamics::EventDriverOptions driver;
  int modes = 8;
  int aero_stations = 10;                 ///< Modal spaces: Gauss points over the aerodynamic span.
  double modal_reference_fraction = 1.0;  ///< Ω_ref/Ω₀ of the mode sets.
  int threads = 1;                        ///< Blades run in parallel on up to this many threads.
  /// Run-time hooks of a long run (`bladesail run`), no input sets them.
  /// Once `cancel` is true every integration stops after its current step
  /// and the run fails "interrupted" (Ctrl-C). `progress` is called from one
  /// thread only (the first blade's, or the coupled rotor's) with the phase
  /// ("periodic start, revolution 3", "transient", "rotor-speed iteration 2,
  /// transient") and the fraction of it done (negative: not known).
  const std::atomic<bool>* cancel = nullptr;
  std::function<void(const std::string& phase, double fraction)> progress;
  /// Empty if valid, else what is wrong.
  std::string validate() const;
};

/// How the blades start (the case's "initial" block).
struct InitialCondition {
  enum class Kind { kStatic, kPeriodic, kGiven };
  Kind kind = Kind::kStatic;
  double max_revolutions = 40.0;  ///< kPeriodic: settling allowance.
  double flap_hinge_rad = 0.0;    ///< kGiven.
  double lag_hinge_rad = 0.0;     ///< kGiven.
};

/// A case: everything but the rotor and the solver settings.
struct Case {
  std::string name;
  std::filesystem::path file;
  operation::Operation operation;
  std::shared_ptr<const environment::ShipEnvironment> environment;
  environment::Atmosphere atmosphere;
  AeroModel aero = AeroModel::kQuasiSteady;
  std::shared_ptr<const aero::Airfoil> airfoil;  ///< The rotor blade's airfoil.
  double history_rate_hz = 50.0;
  /// Downward tip deflection reaching the airframe (%R, positive): drawn on
  /// the tip plots of a run, not a criterion.
  double tip_clearance_pct_R = 18.0;
  InitialCondition initial;
  /// Feedback control of a gimballed rotor's tilt (the case's "gimbal_control").
  std::optional<control::GimbalControlSpec> gimbal_control;
  /// What the controller's feed-forward believes: the mean airwake (no
  /// turbulence) at the anemometer's reading of the wind. Null without it.
  std::shared_ptr<const environment::ShipEnvironment> controller_environment;
};

/// A case file with its rotor and solver settings, as `bladesail run` reads it.
struct LoadedCase {
  rotor::Rotor rotor;
  Case c;
  SolverOptions solver;
  Provenance provenance;              ///< Files read and completed documents.
  std::vector<std::string> warnings;  ///< Checks that passed with a caveat (work_limits.hpp).
};

/// The "solver" block of a completed case or SHOL document.
SolverOptions solver_options_from_json(const nlohmann::json& solver);
/// The "initial" block of a completed case or SHOL document (absent: static
/// for an engagement, periodic otherwise).
InitialCondition initial_condition_from_json(const nlohmann::json& doc,
                                             operation::OperationType type);
/// The "aero" block of a completed document.
AeroModel aero_model_from_json(const nlohmann::json& aero);
/// The environment module's turning direction for a rotor.
environment::Turning turning_of(const rotor::Rotor& rotor);

/// Where the case loaders get the data files a case refers to, by resolved
/// path: empty members read the disk on every call; a study's InputCache
/// (analysis/input_cache.hpp) serves each file once.
struct DataReaders {
  std::function<std::shared_ptr<const aero::Airfoil>(const std::filesystem::path&)> airfoil;
  environment::EnvironmentFiles environment;  ///< Airwake data, turbulence spectra.
  CsvReader profiles;                         ///< Tabulated rotor speed profiles.
};

/// The parts of a completed case or SHOL document they share (name,
/// operation, atmosphere, aerodynamics, the rotor's airfoil, initial
/// condition); the environment and outputs are the caller's. Only the
/// rotor's full speed and airfoil path are read (a case file's "rotor" key,
/// the path of its rotor file, is not: the caller has loaded the rotor).
Case case_from_json(const nlohmann::json& doc, const std::filesystem::path& base_dir,
                    const std::filesystem::path& file, const rotor::Rotor& rotor,
                    const DataReaders& readers = {});
/// Builds c.environment for `wind` and, for a controlled case with
/// feed-forward, c.controller_environment (the mean airwake at the
/// anemometer's reading of `wind`, its errors drawn from the case's seed).
void build_environments(Case& c, const environment::EnvironmentSpec& spec,
                        const environment::Wind& wind, const rotor::Rotor& rotor);
/// The "solver" block of a completed document, validated (InputError at /solver).
SolverOptions validated_solver(const nlohmann::json& doc, const std::string& file);

/// The provenance of a result computed from a document of `kind` ("case",
/// "shol") read from `file`: that file, then the rotor's, the airfoil's, the
/// operation's and the environment's files; the completed documents.
Provenance provenance_of(const SourceFile& file, const std::string& kind,
                         const nlohmann::json& completed, const rotor::Rotor& rotor, const Case& c,
                         const environment::EnvironmentSpec& environment);

/// A completed case document made ready to run on `rotor`: the case with
/// its environment built for the case's wind, the validated solver settings,
/// the environment data (for provenance) and the work checks' warnings.
/// Throws InputError naming `file` and the JSON pointer, or a data file.
struct CaseInputs {
  Case c;
  SolverOptions solver;
  environment::EnvironmentSpec environment;
  std::vector<std::string> warnings;
};
CaseInputs case_inputs_from_json(const nlohmann::json& completed_case,
                                 const std::filesystem::path& base_dir,
                                 const std::filesystem::path& file, const rotor::Rotor& rotor,
                                 const DataReaders& readers = {});

/// Reads and validates a case file and the files it refers to, and refuses
/// unbounded work (work_limits.hpp); throws InputError.
LoadedCase load_case(const std::filesystem::path& file);

/// Time histories at the output rate: one row per output instant.
struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Writes the table atomically (core/output_file.hpp); throws OutputError.
  void write_csv(const std::filesystem::path& file) const;
};

struct SolverStatistics {
  long steps = 0, rejected_steps = 0, newton_iterations = 0, events = 0;
  double wall_time_s = 0.0;
};

/// How the blades' starts were found (the largest over the blades).
struct StartSummary {
  int static_iterations = 0;   ///< Newton iterations of the static solves.
  int revolutions = 0;         ///< Periodic start: revolutions integrated before it repeated.
  int period_revolutions = 0;  ///< Periodic start: revolutions after which it repeats (1–4).
};

/// How a torque-driven rotor speed converged (operation::Drivetrain).
struct RotorSpeedCoupling {
  int iterations = 0;       ///< Blade runs, each along the previous drivetrain solution.
  double change_pct = 0.0;  ///< max |Ω_{k+1} − Ω_k| of the last iteration (%NR).
  bool converged = false;
};

struct Result {
  bool ok = true;
  std::string failure;  ///< Why the run failed, with the blade and time.
  double failure_time_s = 0.0;
  std::vector<BladeMetrics> blades;
  std::optional<HubMetrics> hub;  ///< Teetering and gimballed rotors.
  /// A controlled coupled rotor: the controller's metrics (swashplate commands).
  std::optional<nlohmann::json> control;
  Range rotor_aero_torque_N_m;
  SolverStatistics statistics;
  std::optional<RotorSpeedCoupling> coupling;  ///< Torque-driven cases.
  StartSummary start;
  History history;

  /// Largest downward tip deflection over all blades (%R, positive down).
  double max_down_tip_pct_R() const;
  double max_up_tip_pct_R() const;
  /// "completed: max down 12.3 %R (blade 2, t = 6.1 s, 21 %NR), max up ..."
  std::string one_line() const;
  /// The metrics.json document.
  nlohmann::json metrics_json() const;
};

/// Runs one transient. Never throws for a diverging run (the Result says why);
/// throws ComputationError if the model cannot be built.
Result simulate(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options);

}  // namespace bladesail::analysis
