// The operation of one case, built from its completed JSON: the rotor speed
// profile, the case duration, the initial master-blade azimuth and the control
// settings with their schedules. Immutable; the transient solver evaluates it
// at each time.
//
// Conventions
//  * Angles inside are radians (files give degrees); rotor speeds are
//    fractions Ω/Ω₀ inside and %NR in files and schedules.
//  * The master-blade azimuth is ψ(t) = ψ₀ + ∫₀ᵗ Ω dτ, ψ = 0 over the tail,
//    increasing in the direction of rotation (docs/theory/frames.md); blade k
//    (0-based) of N sits at ψ + 2πk/N.
//  * Pitch of a blade at azimuth ψ: θ0 + θ1c cos ψ + θ1s sin ψ (twist adds on top).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "operation/drivetrain.hpp"
#include "operation/rotor_speed_profile.hpp"
#include "operation/schedule.hpp"

namespace bladesail::operation {

enum class OperationType { kEngage, kDisengage, kConstant };

/// The control settings at one instant.
struct ControlSettings {
  double collective_rad = 0.0;
  double cyclic_cos_rad = 0.0;
  double cyclic_sin_rad = 0.0;
  double spoiler_fraction = 0.0;  ///< 0 when not scheduled.
  double flap_damper_fraction =
      1.0;  ///< Multiplier of the rotor's flap damper; 1 when not scheduled.
  /// Set only when stop retraction is scheduled: true = the droop/flap stops are
  /// retracted (schedule value >= 0.5). Unset: the rotor's retraction speeds apply.
  std::optional<bool> stops_retracted;
};

struct Controls {
  Schedule collective_rad, cyclic_cos_rad, cyclic_sin_rad;  ///< Constants unless scheduled.
  std::optional<Schedule> spoiler_fraction, flap_damper_fraction, stop_retraction_fraction;

  ControlSettings at(double t_s, double rotor_speed_pct) const;
};

struct Operation {
  OperationType type = OperationType::kConstant;
  /// The prescribed rotor speed. For a torque-driven operation: the unloaded
  /// drivetrain solution (no blade inertia, no blade torque), the first guess of
  /// the fixed-point coupling, which the transient solver replaces.
  RotorSpeedProfile profile;
  /// Set for a torque-driven operation (engine and brake torques on the drivetrain).
  std::optional<Drivetrain> drivetrain;
  /// Case length: profile end plus extra time, or torque_driven/duration_s.
  double duration_s = 0.0;
  double initial_azimuth_rad = 0.0;  ///< ψ₀ of the master blade (blade 1).
  Controls controls;
  /// The files the operation was read from (a tabulated profile), for provenance.
  std::vector<SourceFile> source_files;

  /// Ω, Ω̇ and the master-blade azimuth ψ₀ + ∫Ω (unwrapped) at t.
  RotorSpeedSample rotor_speed(double t_s, double omega0_rad_per_s) const;
  ControlSettings controls_at(double t_s) const;
};

/// Reads a (time_s, rotor_speed_pct) CSV table and checks it (at least 2
/// rows, time from 0 strictly increasing, speeds in [0, 200] %NR). Throws
/// InputError naming the file and line. The file read, then parse_profile_csv().
RotorSpeedProfile read_profile_csv(const std::filesystem::path& file);
/// The same from CSV text; `label` names the source in messages.
RotorSpeedProfile parse_profile_csv(const std::string& text, const std::string& label);
/// The same checks, appending issues instead of throwing (for `bladesail validate`).
void check_profile_file(const std::filesystem::path& file, std::vector<InputIssue>& issues);
/// The checks on CSV text (check_profile_file after reading the file).
void check_profile_text(const std::string& text, const std::string& label,
                        std::vector<InputIssue>& issues);

/// Builds the controls from a completed "controls" block.
Controls controls_from_json(const nlohmann::json& controls);

/// Builds the operation from a completed case document (keys "operation",
/// "controls", "initial_azimuth_deg"); relative profile paths resolve against
/// `base_dir`. `file` and the JSON pointers name the input in errors.
/// For a constant operation, the duration is `revolutions` turns at that speed
/// and needs `omega0_rad_per_s` (the rotor's full speed). For a torque-driven
/// one, `drivetrain` is set, the duration is torque_driven/duration_s and
/// `profile` is the unloaded drivetrain solution (first guess only: it ignores
/// the blades' inertia and torque, so it runs up faster than the coupled one).
/// A tabulated profile is read through `tables` (the disk if empty).
Operation operation_from_case(const nlohmann::json& completed_case,
                              const std::filesystem::path& base_dir, double omega0_rad_per_s,
                              const std::string& file = "", const CsvReader& tables = {});

}  // namespace bladesail::operation
