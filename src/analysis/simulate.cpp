#include "analysis/simulate.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "aero/leishman_beddoes.hpp"
#include "aero/quasi_steady.hpp"
#include "analysis/case_schema.hpp"
#include "analysis/coupled_transient.hpp"
#include "analysis/gimbal_control.hpp"
#include "analysis/initial_state.hpp"
#include "analysis/prepared_rotor.hpp"
#include "analysis/torque_coupling.hpp"
#include "analysis/work_limits.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/units.hpp"
#include "dynamics/modal_basis.hpp"
#include "dynamics/shaft_torque.hpp"
#include "structure/blade_model.hpp"

namespace bladesail::analysis {

using nlohmann::json;

std::string SolverOptions::validate() const {
  if (modes < 1) return "modes must be at least 1";
  if (threads < 1) return "threads must be at least 1";
  if (space == SolutionSpace::kFull && driver.scheme == dynamics::Scheme::kRk4) {
    // The explicit limit h < 2.8/ω_max would be set by the element
    // frequencies (about 1e5 rad/s on the bundled meshes): millions of steps.
    return "scheme \"rk4\" cannot run in the full finite element space (its stable step is set "
           "by the highest element frequency, about 10 microseconds): use \"newmark\" or "
           "\"bossak\" there, or a modal space for rk4";
  }
  return driver.validate();
}

SolverOptions solver_options_from_json(const json& j) {
  SolverOptions o;
  const std::string space = j["space"];
  o.space = space == "full"    ? SolutionSpace::kFull
            : space == "modal" ? SolutionSpace::kModal
                               : SolutionSpace::kModalSwapping;
  const std::string scheme = j["scheme"];
  o.driver.scheme = scheme == "rk4" ? dynamics::Scheme::kRk4 : dynamics::Scheme::kNewmark;
  o.driver.newmark.bossak_alpha = scheme == "bossak" ? j["bossak_alpha"].get<double>() : 0.0;
  o.driver.azimuth_step_rad = units::deg(j["azimuth_step_deg"].get<double>());
  o.driver.max_time_step_s = j["max_time_step_s"].get<double>();
  o.driver.step_error_tolerance = j["step_error_tolerance"].get<double>();
  o.modes = j["modes"].get<int>();
  o.aero_stations = j["aero_stations"].get<int>();
  o.modal_reference_fraction = j["modal_reference_speed_pct"].get<double>() / 100.0;
  return o;
}

AeroModel aero_model_from_json(const json& aero) {
  const std::string model = aero["model"];
  return model == "none"               ? AeroModel::kNone
         : model == "leishman_beddoes" ? AeroModel::kLeishmanBeddoes
                                       : AeroModel::kQuasiSteady;
}

environment::Turning turning_of(const rotor::Rotor& r) {
  return r.hub.turning == rotor::Turning::kClockwise ? environment::Turning::kClockwise
                                                     : environment::Turning::kCounterclockwise;
}

InitialCondition initial_condition_from_json(const json& doc, operation::OperationType type) {
  InitialCondition ic;
  if (!doc.contains("initial")) {
    ic.kind = type == operation::OperationType::kEngage ? InitialCondition::Kind::kStatic
                                                        : InitialCondition::Kind::kPeriodic;
    return ic;
  }
  const json& j = doc["initial"];
  const std::string kind = j["type"];
  if (kind == "static") {
    ic.kind = InitialCondition::Kind::kStatic;
  } else if (kind == "periodic") {
    ic.kind = InitialCondition::Kind::kPeriodic;
    ic.max_revolutions = j["max_revolutions"];
  } else {
    ic.kind = InitialCondition::Kind::kGiven;
    ic.flap_hinge_rad = units::deg(j["flap_hinge_deg"].get<double>());
    ic.lag_hinge_rad = units::deg(j["lag_hinge_deg"].get<double>());
  }
  return ic;
}

Case case_from_json(const json& doc, const std::filesystem::path& base_dir,
                    const std::filesystem::path& file, const rotor::Rotor& rotor,
                    const DataReaders& readers) {
  Case c;
  c.name = doc["name"];
  c.file = file;
  c.operation = operation::operation_from_case(doc, base_dir, rotor.hub.rotor_speed_rad_per_s,
                                               file.string(), readers.profiles);
  c.atmosphere = environment::atmosphere_from_json(doc["atmosphere"]);
  c.aero = aero_model_from_json(doc["aero"]);
  c.airfoil = readers.airfoil
                  ? readers.airfoil(rotor.blade.airfoil)
                  : std::make_shared<const aero::Airfoil>(aero::load_airfoil(rotor.blade.airfoil));
  c.initial = initial_condition_from_json(doc, c.operation.type);
  if (doc.contains("gimbal_control")) {
    if (rotor.hub.type != rotor::HubType::kGimballed) {
      throw InputError(
          file.string(), "/gimbal_control",
          "feedback control of the gimbal needs a gimballed rotor; " + rotor.name + " is not one");
    }
    c.gimbal_control = control::gimbal_control_from_json(
        doc["gimbal_control"], doc.contains("anemometer") ? doc["anemometer"] : json());
  }
  return c;
}

void build_environments(Case& c, const environment::EnvironmentSpec& spec,
                        const environment::Wind& wind, const rotor::Rotor& rotor) {
  c.environment = std::make_shared<const environment::ShipEnvironment>(
      spec.build(wind, turning_of(rotor), rotor.hub.radius_m));
  c.controller_environment.reset();
  if (!c.gimbal_control || !c.gimbal_control->feedforward) return;
  const control::WindReading read =
      control::measured_wind({wind.speed_mps, wind.direction_rad}, c.gimbal_control->anemometer,
                             c.gimbal_control->anemometer_seed);
  environment::EnvironmentSpec mean = spec;
  mean.turbulence = {{"model", "none"}};
  c.controller_environment = std::make_shared<const environment::ShipEnvironment>(
      mean.build({read.speed_mps, read.direction_rad}, turning_of(rotor), rotor.hub.radius_m));
}

SolverOptions validated_solver(const json& doc, const std::string& file) {
  SolverOptions o = solver_options_from_json(doc["solver"]);
  if (const std::string why = o.validate(); !why.empty()) throw InputError(file, "/solver", why);
  return o;
}

Provenance provenance_of(const SourceFile& file, const std::string& kind, const json& completed,
                         const rotor::Rotor& rotor, const Case& c,
                         const environment::EnvironmentSpec& environment) {
  Provenance p;
  p.date_utc = iso8601_utc(std::chrono::system_clock::now());
  add_source(p.inputs, file);
  add_sources(p.inputs, rotor.source_files);
  if (c.airfoil) add_sources(p.inputs, c.airfoil->source_files);
  add_sources(p.inputs, c.operation.source_files);
  add_sources(p.inputs, environment.source_files);
  p.completed[kind] = completed;
  p.completed["rotor"] = rotor.document;
  if (c.airfoil) p.completed["airfoil"] = c.airfoil->document;
  return p;
}

CaseInputs case_inputs_from_json(const json& doc, const std::filesystem::path& base_dir,
                                 const std::filesystem::path& file, const rotor::Rotor& rotor,
                                 const DataReaders& readers) {
  CaseInputs in;
  in.c = case_from_json(doc, base_dir, file, rotor, readers);
  in.environment =
      environment::environment_spec_from_case(doc, base_dir, file.string(), readers.environment);
  build_environments(in.c, in.environment, environment::wind_from_json(doc["wind"]), rotor);
  in.c.history_rate_hz = doc["output"]["history_rate_hz"];
  in.c.tip_clearance_pct_R = doc["tip_clearance_pct_R"];
  in.solver = validated_solver(doc, file.string());
  in.warnings = check_work(rotor, in.c, in.solver, doc["wind"]["speed_kt"].get<double>(), true,
                           file.string());
  return in;
}

LoadedCase load_case(const std::filesystem::path& file) {
  const schema::Context context = schema::context_for_file(file);
  const JsonInput in = read_json_input(file);
  const json doc = schema::complete(in.value, case_schema(), context);
  LoadedCase out;
  out.rotor = rotor::load_rotor(context.base_dir / doc["rotor"].get<std::string>());
  CaseInputs parts = case_inputs_from_json(doc, context.base_dir, file, out.rotor);
  out.c = std::move(parts.c);
  out.solver = parts.solver;
  out.warnings = std::move(parts.warnings);
  out.provenance = provenance_of(in.source, "case", doc, out.rotor, out.c, parts.environment);
  return out;
}

// ------------------------------------------------------------------ one blade

namespace {

struct OutputRow {
  double time_s = 0.0;
  dynamics::BladeSample sample;
  double torque_N_m = 0.0;
};

struct BladeRun {
  bool ok = true;
  std::string failure;
  double failure_time_s = 0.0;
  BladeMetrics metrics;
  std::vector<OutputRow> rows;
  std::vector<ShaftSample> shaft;  ///< Torque-driven cases only.
  dynamics::DriverStats stats;
  StartSummary start;
  bool flap_hinge = false, lag_hinge = false;  ///< The blade's root has these hinges.
};

/// a + w (b − a), field by field (the stop clearances too: linear in the
/// hinge angles, they are the clearances at the interpolated angles).
dynamics::BladeSample interpolate(const dynamics::BladeSample& a, const dynamics::BladeSample& b,
                                  double w) {
  auto mix = [w](double x, double y) { return x + w * (y - x); };
  return {mix(a.tip_flap_pct_R, b.tip_flap_pct_R),
          mix(a.tip_flap_rate_pct_R_per_s, b.tip_flap_rate_pct_R_per_s),
          mix(a.tip_lag_pct_R, b.tip_lag_pct_R),
          mix(a.tip_twist_deg, b.tip_twist_deg),
          mix(a.flap_hinge_deg, b.flap_hinge_deg),
          mix(a.lag_hinge_deg, b.lag_hinge_deg),
          mix(a.root_flap_moment_N_m, b.root_flap_moment_N_m),
          mix(a.root_lag_moment_N_m, b.root_lag_moment_N_m),
          mix(a.root_torsion_moment_N_m, b.root_torsion_moment_N_m),
          mix(a.droop_clearance_deg, b.droop_clearance_deg),
          mix(a.flap_clearance_deg, b.flap_clearance_deg),
          mix(a.lag_clearance_deg, b.lag_clearance_deg),
          mix(a.lead_clearance_deg, b.lead_clearance_deg)};
}

/// The structural model is linear in the hinge angles: a run whose hinges
/// swing beyond this range is reported as failed rather than as an answer.
constexpr double kMaxHingeDeg = 30.0;

void check_small_angles(BladeRun& run) {
  const auto& m = run.metrics;
  for (const auto& [name, range] :
       {std::pair{"flap", &m.flap_hinge()}, std::pair{"lag", &m.lag_hinge()}}) {
    for (const Extreme* e : {&range->max(), &range->min()}) {
      if (!e->empty() && std::abs(e->value) > kMaxHingeDeg) {
        run.ok = false;
        run.failure = std::string(name) + " hinge angle " + std::to_string(e->value) +
                      " deg at t = " + std::to_string(e->time_s) +
                      " s is beyond the +-30 deg range of the small-angle "
                      "model (does the rotor need stops?)";
        run.failure_time_s = e->time_s;
        return;
      }
    }
  }
}

/// The section models of a case, shared read-only by its blades.
struct SectionModels {
  std::unique_ptr<aero::QuasiSteadyModel> quasi_steady;
  std::unique_ptr<aero::LeishmanBeddoesModel> unsteady;
  explicit SectionModels(const Case& c) {
    if (c.aero == AeroModel::kQuasiSteady) {
      quasi_steady = std::make_unique<aero::QuasiSteadyModel>(c.airfoil);
    } else if (c.aero == AeroModel::kLeishmanBeddoes) {
      unsteady = std::make_unique<aero::LeishmanBeddoesModel>(c.airfoil);
    }
  }
};

/// What every blade of one case shares: the rotor's preparation (model, modal
/// basis; prepared_rotor.hpp) and the case's section models.
struct Prepared {
  const structure::BladeModel& model;
  const SectionModels& sections;
  const dynamics::ModalBasis* basis;
  double shaft_interval_s = 0.0;  ///< > 0: record the shaft torques at about this interval.
};

BladeRun run_blade(const rotor::Rotor& rotor, const Case& c, const SolverOptions& all_blades,
                   const Prepared& prepared, int blade) {
  SolverOptions options = all_blades;
  if (blade != 0) options.progress = nullptr;  // the first blade reports for all
  const structure::BladeModel& model = prepared.model;
  const SectionModels& sections = prepared.sections;
  const dynamics::ModalBasis* basis = prepared.basis;
  const dynamics::BladeCase bc{rotor,
                               model,
                               *c.environment,
                               c.operation,
                               sections.quasi_steady.get(),
                               c.atmosphere.density_kg_per_m3,
                               c.atmosphere.gravity_m_per_s2,
                               2.0 * units::kPi * blade / rotor.hub.blades,
                               sections.unsteady.get()};
  BladeRun run;
  run.flap_hinge = model.root_dofs().flap_hinge.has_value();
  run.lag_hinge = model.root_dofs().lag_hinge.has_value();
  dynamics::MotionState s;
  try {
    s = initial_state(bc, c.initial, options, basis, run.start);
  } catch (const StartFailure& e) {
    run.ok = false;
    run.failure = e.what();
    return run;
  }
  const std::unique_ptr<dynamics::BladeSystem> owned = make_blade_system(bc, options, basis);
  dynamics::BladeSystem& system = *owned;
  system.enter(s);
  const double dt_out = 1.0 / c.history_rate_hz;
  double next_output = 0.0;
  dynamics::BladeSample previous;
  double previous_t = 0.0;
  auto observe = [&](const dynamics::MotionState& st) {
    const operation::RotorSpeedSample rs = dynamics::rotor_speed_at(bc, st.t);
    const double psi = c.operation.initial_azimuth_rad + rs.azimuth_rad + bc.azimuth_offset_rad;
    const Instant when{st.t, 100.0 * rs.fraction, std::fmod(psi * units::kRadToDeg, 360.0)};
    const dynamics::BladeSample sample = system.sample(st);
    run.metrics.observe(sample, when);
    const bool output = next_output <= st.t + 1e-9;
    const bool shaft =
        prepared.shaft_interval_s > 0.0 &&
        (run.shaft.empty() || st.t >= run.shaft.back().time_s + prepared.shaft_interval_s);
    const double torque = output || shaft ? system.aero_torque_at(st) : 0.0;
    if (output) {
      // Rows at the exact output instants, interpolated between step ends (the
      // torque is the step end's).
      while (next_output <= st.t + 1e-9) {
        const double span = st.t - previous_t;
        const double w = span > 0.0 ? std::clamp((next_output - previous_t) / span, 0.0, 1.0) : 1.0;
        run.rows.push_back({next_output, interpolate(previous, sample, w), torque});
        next_output = dt_out * static_cast<double>(run.rows.size());
      }
    }
    previous = sample;
    previous_t = st.t;
    if (shaft) run.shaft.push_back({st.t, torque, system.lag_momentum(st)});
    if (output && options.progress) options.progress("transient", st.t / c.operation.duration_s);
  };
  const dynamics::DriverOutcome out = dynamics::integrate(
      system, s, c.operation.duration_s,
      [&](double t) {
        return c.operation.profile.at(t, rotor.hub.rotor_speed_rad_per_s).omega_rad_per_s;
      },
      options.driver, observe, options.cancel);
  run.ok = out.ok;
  run.failure = out.failure;
  run.failure_time_s = out.failure_time_s;
  run.stats = out.stats;
  run.metrics.impacts() = system.impacts();
  if (run.ok) check_small_angles(run);
  return run;
}

void merge_history(const std::vector<BladeRun>& runs, const Case& c, double omega0, Result& r) {
  History& h = r.history;
  h.columns = {"time_s", "rotor_speed_pct", "azimuth_deg"};
  const char* names[] = {"tip_flap_pct_R",      "tip_lag_pct_R",          "tip_twist_deg",
                         "flap_hinge_deg",      "lag_hinge_deg",          "root_flap_moment_N_m",
                         "root_lag_moment_N_m", "root_torsion_moment_N_m"};
  for (std::size_t b = 0; b < runs.size(); ++b) {
    for (const char* n : names) h.columns.push_back(std::string(n) + "_" + std::to_string(b + 1));
  }
  h.columns.push_back("rotor_aero_torque_N_m");
  // The stop contact after the torque: the columns before keep their places.
  const bool flap_contact = runs.front().flap_hinge, lag_contact = runs.front().lag_hinge;
  for (std::size_t b = 0; b < runs.size(); ++b) {
    if (flap_contact) h.columns.push_back("flap_stop_contact_" + std::to_string(b + 1));
    if (lag_contact) h.columns.push_back("lag_stop_contact_" + std::to_string(b + 1));
  }
  std::size_t rows = runs.front().rows.size();
  for (const auto& run : runs) rows = std::min(rows, run.rows.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const double t = runs.front().rows[k].time_s;
    const operation::RotorSpeedSample rs = c.operation.profile.at(t, omega0);
    const double psi = c.operation.initial_azimuth_rad + rs.azimuth_rad;
    std::vector<double> row{t, 100.0 * rs.fraction, std::fmod(psi * units::kRadToDeg, 360.0)};
    double torque = 0.0;
    for (const auto& run : runs) {
      const dynamics::BladeSample& s = run.rows[k].sample;
      row.insert(row.end(), {s.tip_flap_pct_R, s.tip_lag_pct_R, s.tip_twist_deg, s.flap_hinge_deg,
                             s.lag_hinge_deg, s.root_flap_moment_N_m, s.root_lag_moment_N_m,
                             s.root_torsion_moment_N_m});
      torque += run.rows[k].torque_N_m;
    }
    row.push_back(torque);
    for (const auto& run : runs) {
      const dynamics::BladeSample& s = run.rows[k].sample;
      if (flap_contact) row.push_back(s.flap_stop_contact());
      if (lag_contact) row.push_back(s.lag_stop_contact());
    }
    r.rotor_aero_torque_N_m.observe(torque, {t, 100.0 * rs.fraction, row[2]});
    h.rows.push_back(std::move(row));
  }
}

std::vector<BladeRun> run_blades(const rotor::Rotor& rotor, const Case& c,
                                 const SolverOptions& options, const Prepared& prepared) {
  const int blades = rotor.hub.blades;
  std::vector<BladeRun> runs(static_cast<std::size_t>(blades));
  // An exception must not leave an OpenMP region (std::terminate): each
  // blade's is kept and the first rethrown after the region.
  std::vector<std::exception_ptr> errors(runs.size());
#pragma omp parallel for num_threads(options.threads) schedule(static, 1)
  for (int b = 0; b < blades; ++b) {
    try {
      runs[static_cast<std::size_t>(b)] = run_blade(rotor, c, options, prepared, b);
    } catch (...) {
      errors[static_cast<std::size_t>(b)] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return runs;
}

Result assemble(const std::vector<BladeRun>& runs, const Case& c, double omega0) {
  Result r;
  for (std::size_t b = 0; b < runs.size(); ++b) {
    const BladeRun& run = runs[b];
    r.blades.push_back(run.metrics);
    r.statistics.steps += run.stats.steps;
    r.statistics.rejected_steps += run.stats.rejected_steps;
    r.statistics.newton_iterations += run.stats.newton_iterations;
    r.statistics.events += run.stats.events;
    r.start.static_iterations = std::max(r.start.static_iterations, run.start.static_iterations);
    r.start.revolutions = std::max(r.start.revolutions, run.start.revolutions);
    r.start.period_revolutions = std::max(r.start.period_revolutions, run.start.period_revolutions);
    if (!run.ok && r.ok) {
      r.ok = false;
      r.failure = "blade " + std::to_string(b + 1) + ": " + run.failure;
      r.failure_time_s = run.failure_time_s;
    }
  }
  merge_history(runs, c, omega0, r);
  return r;
}

/// The torque-driven case: the blades run along each iterate of the rotor
/// speed, recording what they demand of the shaft (torque_coupling.hpp).
Result torque_driven(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options,
                     Prepared prepared) {
  const operation::Drivetrain& d = *c.operation.drivetrain;
  const double omega0 = rotor.hub.rotor_speed_rad_per_s;
  const double blades_inertia =
      rotor.hub.blades * dynamics::blade_shaft_inertia_kg_m2(prepared.model, rotor);
  prepared.shaft_interval_s = 0.5 * d.time_step_s;
  int iteration = 0;
  const auto run_along = [&](const operation::RotorSpeedProfile& profile, ShaftHistory& shaft) {
    Case along = c;
    along.operation.profile = profile;
    SolverOptions reported = options;
    if (options.progress) {
      const std::string prefix = "rotor-speed iteration " + std::to_string(++iteration) + ", ";
      reported.progress = [&options, prefix](const std::string& phase, double fraction) {
        options.progress(prefix + phase, fraction);
      };
    }
    std::vector<BladeRun> runs = run_blades(rotor, along, reported, prepared);
    shaft.clear();
    for (BladeRun& run : runs) shaft.push_back(std::move(run.shaft));
    return assemble(runs, along, omega0);
  };
  return couple_drivetrain(d, omega0, blades_inertia, c.operation.duration_s, run_along);
}

}  // namespace

namespace {

Result run_prepared(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options,
                    const PreparedRotor& prepared_rotor,
                    std::chrono::steady_clock::time_point start) {
  const SectionModels sections(c);  // Per case (airfoil, aerodynamic model), cheap.
  if (prepared_rotor.coupled_basis() != nullptr) {
    const CoupledPreparation coupled{*prepared_rotor.blade_rotor(), prepared_rotor.model(),
                                     *prepared_rotor.coupled_basis()};
    std::unique_ptr<RotorController> controller;
    try {
      controller = make_gimbal_controller(rotor, c, coupled);
    } catch (const ControlDesignFailure& e) {
      Result failed;
      failed.ok = false;
      failed.failure = e.what();
      return failed;
    }
    Result r = simulate_coupled(rotor, c, options, coupled, sections.quasi_steady.get(),
                                sections.unsteady.get(), controller.get());
    r.statistics.wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  }
  const Prepared prepared{prepared_rotor.model(), sections, prepared_rotor.basis()};
  Result r = c.operation.drivetrain ? torque_driven(rotor, c, options, prepared)
                                    : assemble(run_blades(rotor, c, options, prepared), c,
                                               rotor.hub.rotor_speed_rad_per_s);
  r.statistics.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace

Result simulate(const rotor::Rotor& rotor, const Case& c, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  // Unkeyed: this call's own, for any Rotor (also one edited in memory).
  const PreparedRotor prepared(rotor, start_collective_rad(c), options, "");
  return run_prepared(rotor, c, options, prepared, start);
}

Result simulate(const PreparedRotor& prepared, const rotor::Rotor& rotor, const Case& c,
                const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  prepared.check(rotor, start_collective_rad(c), options);
  return run_prepared(rotor, c, options, prepared, start);
}

// ------------------------------------------------------------------ reporting

double Result::max_down_tip_pct_R() const {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& b : blades) {
    if (!b.tip_flap().min().empty()) worst = std::max(worst, -b.tip_flap().min().value);
  }
  return worst;
}

double Result::max_up_tip_pct_R() const {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& b : blades) {
    if (!b.tip_flap().max().empty()) worst = std::max(worst, b.tip_flap().max().value);
  }
  return worst;
}

std::string Result::one_line() const {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2);
  if (ok) {
    s << "completed: max down tip " << max_down_tip_pct_R() << " %R, max up tip "
      << max_up_tip_pct_R() << " %R, ";
  } else {
    s << "FAILED at t = " << std::setprecision(3) << failure_time_s << " s (" << failure << "): ";
  }
  s << statistics.steps << " steps, " << std::setprecision(3) << statistics.wall_time_s << " s";
  return s.str();
}

json Result::metrics_json() const {
  json j;
  j["status"] = ok ? "completed" : "failed";
  if (ok) {
    j["max_down_tip_pct_R"] = max_down_tip_pct_R();
    j["max_up_tip_pct_R"] = max_up_tip_pct_R();
    j["blades"] = json::array();
    for (const auto& b : blades) j["blades"].push_back(b.to_json());
    j["rotor_aero_torque_N_m"] = rotor_aero_torque_N_m.to_json();
    if (hub) j["hub"] = hub->to_json();
    if (control) j["control"] = *control;
  } else {
    // A failed run reports why, where and when, and no results.
    j["failure"] = {{"reason", failure}, {"time_s", failure_time_s}};
    j["max_down_tip_pct_R"] = nullptr;
    j["max_up_tip_pct_R"] = nullptr;
    j["blades"] = nullptr;
    j["rotor_aero_torque_N_m"] = nullptr;
    if (hub) j["hub"] = nullptr;
    if (control) j["control"] = nullptr;
  }
  j["start"] = {{"static_iterations", start.static_iterations},
                {"revolutions", start.revolutions},
                {"period_revolutions", start.period_revolutions}};
  j["solver"] = {{"steps", statistics.steps},
                 {"rejected_steps", statistics.rejected_steps},
                 {"newton_iterations", statistics.newton_iterations},
                 {"events", statistics.events},
                 {"wall_time_s", statistics.wall_time_s}};
  if (coupling) {
    j["rotor_speed_coupling"] = {{"iterations", coupling->iterations},
                                 {"last_change_pct", coupling->change_pct},
                                 {"converged", coupling->converged}};
  }
  return j;
}

void History::write_csv(const std::filesystem::path& file) const {
  AtomicFile csv(file);
  std::ostream& out = csv.stream();
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << "\n";
  // %.8g through to_chars: the same text as the stream at precision 8, at a
  // tenth of the cost (the history is written for every transient).
  std::string line;
  char number[32];
  for (const auto& row : rows) {
    line.clear();
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i) line += ',';
      const auto r =
          std::to_chars(number, number + sizeof number, row[i], std::chars_format::general, 8);
      line.append(number, r.ptr);
    }
    line += '\n';
    out << line;
  }
  csv.commit();
}

}  // namespace bladesail::analysis
