// The run plots: one gnuplot script per plot, reading the run's history.csv
// (copied into the output folder when it is not the run folder) by column
// name, plus two small extracts the history does not hold as such: the stop
// angles where engaged (hinge_stops.csv, hub_restraint.csv). Conventions:
//  * tip_flap_pct_R is positive up; the tip clearance is a downward deflection
//    (metrics.json tip_clearance_pct_R > 0), so its line is at −clearance;
//  * a stop-contact column holds the solver's state at each row (−1 lower
//    stop, +1 upper, 0 free); a contact interval is shaded from its first row
//    to the next free row (the state is held between rows);
//  * a stop is engaged by the rotor's own rule (structure/hinge_elements:
//    retracts above retract_above_pct on run-up, re-engages below
//    reengage_below_pct), applied at the rows' rotor speeds; its line breaks
//    where retracted (NaN in the extract);
//  * every text from an input (case and rotor name) and every column or file
//    name reaches a script only through gnuplot_quote.
#include "report/run_plots.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/json_file.hpp"
#include "core/output_file.hpp"
#include "core/process.hpp"
#include "core/quoting.hpp"
#include "report/gnuplot.hpp"

namespace bladesail::report {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kHistory = "history.csv";
constexpr const char* kStops = "hinge_stops.csv";
constexpr const char* kRestraint = "hub_restraint.csv";
constexpr const char* kStems[] = {"tip_vs_time",  "tip_vs_speed", "hinge_angles", "rotor_speed",
                                  "root_moments", "rotor_torque", "hub_tilt"};
constexpr const char* kColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd",
                                   "#8c564b", "#e377c2", "#17becf", "#7f7f7f"};
/// At most this many shaded contact intervals per panel (a chattering blade
/// could make thousands; the rest are left out and the caption says so).
constexpr std::size_t kMaxShaded = 500;

const char* color(int blade) { return kColors[blade % 8]; }

/// What the plots read of a run folder.
struct Run {
  std::string metrics_file, history_file;
  json metrics;
  std::string history_text;
  CsvTable history;
  std::string case_name, rotor_name;
  int blades = 0;
  double clearance_pct_R = 0.0;  ///< 0: none recorded (an older run), no line.
  json hub;                      ///< provenance.completed.rotor.hub
  bool stop_schedule = false;    ///< The case retracts the flap stops by a schedule.
};

const json& at(const json& doc, const std::string& pointer, const std::string& file,
               const std::string& expected) {
  const json::json_pointer p(pointer);
  if (!doc.contains(p)) throw InputError(file, pointer, "expected " + expected);
  return doc.at(p);
}

std::string text_at(const json& doc, const std::string& pointer, const std::string& file) {
  const json& v = at(doc, pointer, file, "a string");
  if (!v.is_string()) throw InputError(file, pointer, "expected a string, got " + v.dump());
  return v.get<std::string>();
}

void read_metrics(const fs::path& run_dir, Run& r) {
  r.metrics_file = (run_dir / "metrics.json").string();
  r.metrics = read_json_file(run_dir / "metrics.json");
  const std::string status = text_at(r.metrics, "/status", r.metrics_file);
  if (status != "completed") {
    throw InputError(
        r.metrics_file, "/status",
        "expected \"completed\" (a failed run has no history to plot), got \"" + status + "\"");
  }
  r.case_name = text_at(r.metrics, "/case", r.metrics_file);
  r.rotor_name = text_at(r.metrics, "/rotor", r.metrics_file);
  if (r.metrics.contains("tip_clearance_pct_R")) {
    const json& c = r.metrics["tip_clearance_pct_R"];
    if (!c.is_number() || !(c.get<double>() > 0.0)) {
      throw InputError(r.metrics_file, "/tip_clearance_pct_R",
                       "expected a positive number, got " + c.dump());
    }
    r.clearance_pct_R = c.get<double>();
  }
  r.hub = at(r.metrics, "/provenance/completed/rotor/hub", r.metrics_file,
             "the completed rotor document (provenance of a bladesail run)");
  r.stop_schedule = r.metrics.contains(
      json::json_pointer("/provenance/completed/case/controls/schedules/stop_retraction_fraction"));
}

Run read_run(const fs::path& run_dir) {
  Run r;
  read_metrics(run_dir, r);
  r.history_file = (run_dir / kHistory).string();
  r.history_text = read_input_file(run_dir / kHistory).bytes;
  r.history = CsvTable::parse(r.history_text, r.history_file);
  while (r.history.has_column("tip_flap_pct_R_" + std::to_string(r.blades + 1))) ++r.blades;
  if (r.blades == 0 || r.history.rows() == 0) {
    throw InputError(r.history_file, "",
                     "expected the rows of a bladesail run history (columns time_s, "
                     "tip_flap_pct_R_1, ...)");
  }
  // Every column the plots always read, checked before anything is written.
  std::vector<std::string> required{"time_s", "rotor_speed_pct", "rotor_aero_torque_N_m"};
  for (int b = 1; b <= r.blades; ++b) {
    for (const char* n :
         {"tip_flap_pct_R_", "flap_hinge_deg_", "lag_hinge_deg_", "root_flap_moment_N_m_",
          "root_lag_moment_N_m_", "root_torsion_moment_N_m_"}) {
      required.push_back(n + std::to_string(b));
    }
  }
  for (const std::string& c : required) (void)r.history.column(c);
  return r;
}

/// A history column for a script: checked to exist (InputError naming the
/// file otherwise), as a quoted gnuplot literal.
std::string col(const Run& r, const std::string& name) {
  (void)r.history.column(name);
  return gnuplot_quote(name);
}

std::string blade_col(const Run& r, const std::string& name, int blade) {
  return col(r, name + "_" + std::to_string(blade + 1));
}

// ------------------------------------------------------------------ scripts

/// The script's head up to its first plot: SVG output `stem`.svg of w × h
/// px, comma-separated data with '#' comments, grid and key.
void preamble(std::ostream& g, const std::string& stem, int w, int h, const std::string& what) {
  g << "# " << what << ": written by bladesail; edit and re-run in this folder:\n"
    << "#   gnuplot " << stem << ".gp\n"
    << "# " << kHistory << ": the run's history (columns read by name).\n"
    << "set terminal svg size " << w << "," << h
    << " dynamic noenhanced font 'Helvetica,12' background '#ffffff'\n"
    << "set output " << gnuplot_quote(stem + ".svg") << "\n"
    << "set datafile separator ','\n"
    << "set datafile commentschars '#'\n"
    << "set grid lc rgb '#dddddd'\n"
    << "set key outside right top\n"
    << "set autoscale xfix\n"
    << "set offsets 0, 0, graph 0.05, graph 0.05\n"
    // Fixed side margins: the panels of a multiplot share their time axis.
    << "set lmargin at screen 0.09\n"
    << "set rmargin at screen 0.80\n"
    << "history = " << gnuplot_quote(kHistory) << "\n";
}

/// A three-line title: the case name, the rotor name, what is shown.
std::string title_expr(const Run& r, const std::string& what) {
  const std::string nl = " . \"\\n\" . ";
  return gnuplot_quote(r.case_name) + nl + gnuplot_quote(r.rotor_name) + nl + gnuplot_quote(what);
}

/// `history using X:Y`: x and y are quoted column names or expressions over column(...).
std::string using_xy(const std::string& x, const std::string& y) {
  return "history using " + x + ":" + y;
}

/// One line per blade of history column `name` against column `x`, scaled by `scale`.
void blade_lines(std::ostream& g, const Run& r, const std::string& x, const std::string& name,
                 double scale = 1.0) {
  for (int b = 0; b < r.blades; ++b) {
    const std::string y =
        scale == 1.0 ? blade_col(r, name, b)
                     : "(column(" + blade_col(r, name, b) + ") * " + shortest_number(scale) + ")";
    g << (b == 0 ? "" : ", \\\n     ") << using_xy(x, y) << " with lines lw 1.5 lc rgb '"
      << color(b) << "' title " << gnuplot_quote("blade " + std::to_string(b + 1));
  }
}

std::string tip_script(const Run& r, const std::string& stem, bool vs_speed) {
  std::ostringstream g;
  preamble(g, stem, 900, 560,
           vs_speed ? "tip deflection vs rotor speed" : "tip deflection vs time");
  const std::string x = vs_speed ? col(r, "rotor_speed_pct") : col(r, "time_s");
  g << "set xlabel " << gnuplot_quote(vs_speed ? "rotor speed (%NR)" : "time (s)") << "\n"
    << "set ylabel 'tip deflection (%R, positive up)'\n"
    << "set title "
    << title_expr(r, vs_speed ? "blade tip deflection against rotor speed"
                              : "blade tip deflection against time")
    << "\n";
  if (r.clearance_pct_R > 0.0) {
    g << "clearance = " << shortest_number(r.clearance_pct_R)
      << "  # tip clearance (%R downward): the line at -clearance\n";
  }
  g << "plot ";
  blade_lines(g, r, x, "tip_flap_pct_R");
  if (r.clearance_pct_R > 0.0) {
    g << ", \\\n     -clearance with lines dt 2 lw 2 lc rgb '#d62728' title "
         "sprintf('tip clearance (-%g %%R)', clearance)";
  }
  g << "\n";
  return g.str();
}

std::string single_script(const Run& r, const std::string& stem, const std::string& what,
                          const std::string& ylabel, const std::string& y) {
  std::ostringstream g;
  preamble(g, stem, 900, 480, what);
  g << "set xlabel 'time (s)'\n"
    << "set ylabel " << gnuplot_quote(ylabel) << "\n"
    << "set title " << title_expr(r, what) << "\n"
    << "plot " << using_xy(col(r, "time_s"), y) << " with lines lw 1.5 lc rgb '" << color(0)
    << "' notitle\n";
  return g.str();
}

std::string moments_script(const Run& r, const std::string& stem) {
  std::ostringstream g;
  preamble(g, stem, 900, 900, "root moments vs time");
  g << "set multiplot layout 3,1 title " << title_expr(r, "blade root moments against time")
    << "\n";
  const std::pair<const char*, const char*> panels[] = {
      {"root_flap_moment_N_m", "root flap moment (kN m)"},
      {"root_lag_moment_N_m", "root lag moment (kN m)"},
      {"root_torsion_moment_N_m", "root torsion moment (kN m)"}};
  for (const auto& [name, label] : panels) {
    g << "set ylabel " << gnuplot_quote(label) << "\n"
      << (std::string(name) == "root_torsion_moment_N_m" ? "set xlabel 'time (s)'\n" : "")
      << "plot ";
    blade_lines(g, r, col(r, "time_s"), name, 1e-3);
    g << "\n";
  }
  g << "unset multiplot\n";
  return g.str();
}

// ------------------------------------------------------------ stop extracts

/// Whether a stop document of the completed rotor is engaged at each row.
std::vector<bool> engaged_rows(const json& stop, const std::vector<double>& speed_pct) {
  std::vector<bool> out;
  bool engaged = true;
  const bool retracts = stop.contains("retract_above_pct");
  const double above = retracts ? stop["retract_above_pct"].get<double>() : 0.0;
  const double below = stop.value("reengage_below_pct", above);
  for (double s : speed_pct) {
    if (retracts) engaged = engaged ? s <= above : s < below;
    out.push_back(engaged);
  }
  return out;
}

/// A stop line: its name, angle and engagement at each row.
struct StopLine {
  std::string name;  ///< Column of the extract ("droop_deg").
  std::string label;
  double angle_deg = 0.0;
  std::vector<bool> engaged;
  int dash = 2;  ///< gnuplot dash type: 2 a lower stop, 4 an upper one.
};

/// Writes `file` in out_dir: time_s and each line's angle (NaN where retracted).
void write_stop_extract(const Run& r, const fs::path& file, const std::vector<StopLine>& lines) {
  AtomicFile f(file);
  std::ostream& s = f.stream();
  s << "# stop angles (deg) where engaged, NaN where retracted (bladesail run plots)\ntime_s";
  for (const StopLine& l : lines) s << "," << l.name;
  s << "\n";
  const std::vector<double>& t = r.history.column("time_s");
  for (std::size_t i = 0; i < t.size(); ++i) {
    s << shortest_number(t[i]);
    for (const StopLine& l : lines)
      s << "," << (l.engaged[i] ? shortest_number(l.angle_deg) : "NaN");
    s << "\n";
  }
  f.commit();
}

/// One contact interval of a blade: the rows [first, end) hold `side`.
struct Interval {
  double t0 = 0.0, t1 = 0.0;
};

/// The rows of `contact` that are nonzero, as time intervals from the first
/// row of each run to the next free row (or the last row).
std::vector<Interval> contact_intervals(const std::vector<double>& t,
                                        const std::vector<double>& contact) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < t.size();) {
    if (!(contact[i] != 0.0) || std::isnan(contact[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && contact[j] != 0.0 && !std::isnan(contact[j])) ++j;
    out.push_back({t[i], t[j < t.size() ? j : t.size() - 1]});
    i = j;
  }
  return out;
}

/// `set object` rectangles shading the contact intervals of column `name`
/// (per blade when `per_blade`), behind the curves in the blade's colour.
/// Returns the intervals left out (beyond kMaxShaded).
std::size_t shade_contacts(std::ostream& g, const Run& r, const std::string& name, bool per_blade) {
  const std::vector<double>& t = r.history.column("time_s");
  std::size_t drawn = 0, left = 0;
  const int n = per_blade ? r.blades : 1;
  for (int b = 0; b < n; ++b) {
    const std::string c = per_blade ? name + "_" + std::to_string(b + 1) : name;
    for (const Interval& iv : contact_intervals(t, r.history.column(c))) {
      if (drawn == kMaxShaded) {
        ++left;
        continue;
      }
      g << "set object " << ++drawn << " rect from first " << shortest_number(iv.t0)
        << ", graph 0 to first " << shortest_number(iv.t1) << ", graph 1 behind fc rgb '"
        << color(b) << "' fs transparent solid 0.15 noborder\n";
    }
  }
  return left;
}

std::string shading_note(std::size_t left) {
  return left == 0 ? std::string()
                   : " (" + std::to_string(left) + " more contact intervals not shaded)";
}

/// The rotor's stops on one hinge that exist, as lines.
std::vector<StopLine> hinge_stop_lines(const Run& r, bool flap) {
  std::vector<StopLine> out;
  const json stops = r.hub.value("stops", json::object());
  const std::vector<double>& speed = r.history.column("rotor_speed_pct");
  const std::pair<const char*, const char*> names[] = {
      flap ? std::pair{"droop", "droop stop"} : std::pair{"lag", "lag stop"},
      flap ? std::pair{"flap", "flap stop"} : std::pair{"lead", "lead stop"}};
  for (int i = 0; i < 2; ++i) {
    const auto& [key, label] = names[i];
    // A flap stop retracted by the case's schedule has no line (its engagement
    // depends on the schedule, not on the rotor's rule).
    if (!stops.contains(key) || (flap && r.stop_schedule)) continue;
    const json& s = stops[key];
    out.push_back({std::string(key) + "_deg", label,
                   at(s, "/angle_deg", r.metrics_file, "a stop angle").get<double>(),
                   engaged_rows(s, speed), i == 0 ? 2 : 4});
  }
  return out;
}

void stop_lines(std::ostream& g, const std::vector<StopLine>& lines, const char* file) {
  for (const StopLine& l : lines) {
    g << ", \\\n     " << gnuplot_quote(file) << " using " << gnuplot_quote("time_s") << ":"
      << gnuplot_quote(l.name) << " with lines dt " << l.dash << " lw 2 lc rgb '#444444' title "
      << gnuplot_quote(l.label);
  }
}

/// One hinge panel: the angle of each blade, the stops, the contact shaded.
void hinge_panel(std::ostream& g, const Run& r, bool flap, const std::vector<StopLine>& lines) {
  const std::string contact = flap ? "flap_stop_contact" : "lag_stop_contact";
  const std::size_t left = shade_contacts(g, r, contact, true);
  g << "set ylabel "
    << gnuplot_quote(flap ? "flap hinge angle (deg, up)" + shading_note(left)
                          : "lag hinge angle (deg, lead)" + shading_note(left))
    << "\nplot ";
  blade_lines(g, r, col(r, "time_s"), flap ? "flap_hinge_deg" : "lag_hinge_deg");
  stop_lines(g, lines, kStops);
  g << "\nunset object\n";
}

std::string hinge_script(const Run& r, const std::string& stem, const fs::path& out_dir) {
  const bool flap = r.history.has_column("flap_stop_contact_1");
  const bool lag = r.history.has_column("lag_stop_contact_1");
  std::vector<StopLine> flap_lines = flap ? hinge_stop_lines(r, true) : std::vector<StopLine>{};
  std::vector<StopLine> lag_lines = lag ? hinge_stop_lines(r, false) : std::vector<StopLine>{};
  std::vector<StopLine> all = flap_lines;
  all.insert(all.end(), lag_lines.begin(), lag_lines.end());
  write_stop_extract(r, out_dir / kStops, all);
  std::ostringstream g;
  preamble(g, stem, 900, flap && lag ? 820 : 480, "hinge angles vs time");
  g << "set multiplot layout " << (flap && lag ? 2 : 1) << ",1 title "
    << title_expr(r, std::string("hinge angles; dashed: stops where engaged") +
                         (r.stop_schedule ? " (flap stops on a schedule: not drawn)" : "") +
                         "; shaded: stop contact (blade colours)")
    << "\n";
  if (flap) {
    if (!lag) g << "set xlabel 'time (s)'\n";
    hinge_panel(g, r, true, flap_lines);
  }
  if (lag) {
    g << "set xlabel 'time (s)'\n";
    hinge_panel(g, r, false, lag_lines);
  }
  g << "unset multiplot\n";
  return g.str();
}

// ---------------------------------------------------------------- hub tilt

/// The hub's restraint document (gimbal restraint, teeter stops), or null.
json restraint_of(const Run& r) {
  for (const char* p : {"/gimbal/restraint", "/teeter/stops"}) {
    if (r.hub.contains(json::json_pointer(p))) return r.hub.at(json::json_pointer(p));
  }
  return nullptr;
}

/// The tilt panel: the tilt columns, the restraint (±angle for a teeter),
/// its contact shaded.
void tilt_panel(std::ostream& g, const Run& r, const fs::path& out_dir, bool gimbal) {
  const json restraint = restraint_of(r);
  std::vector<StopLine> lines;
  if (restraint.is_object()) {
    const double a = at(restraint, "/angle_deg", r.metrics_file, "a restraint angle").get<double>();
    const std::vector<bool> e = engaged_rows(restraint, r.history.column("rotor_speed_pct"));
    lines.push_back({"restraint_deg", gimbal ? "restraint (on |tilt|)" : "teeter stops", a, e});
    if (!gimbal) lines.push_back({"restraint_neg_deg", "", -a, e});
  }
  write_stop_extract(r, out_dir / kRestraint, lines);
  const std::size_t left = r.history.has_column("restraint_contact")
                               ? shade_contacts(g, r, "restraint_contact", false)
                               : 0;
  g << "set ylabel "
    << gnuplot_quote((gimbal ? "gimbal tilt (deg)" : "teeter angle (deg)") + shading_note(left))
    << "\nplot ";
  const std::string t = col(r, "time_s");
  const std::pair<const char*, const char*> cols[] = {{"gimbal_tilt_deg", "|tilt|"},
                                                      {"gimbal_tilt_cos_deg", "tilt cos"},
                                                      {"gimbal_tilt_sin_deg", "tilt sin"},
                                                      {"teeter_deg", "teeter angle"}};
  int k = 0;
  for (const auto& [name, label] : cols) {
    if (!r.history.has_column(name)) continue;
    g << (k == 0 ? "" : ", \\\n     ") << using_xy(t, col(r, name)) << " with lines lw 1.5 lc rgb '"
      << color(k) << "' title " << gnuplot_quote(label);
    ++k;
  }
  for (const StopLine& l : lines) {
    g << ", \\\n     " << gnuplot_quote(kRestraint) << " using " << gnuplot_quote("time_s") << ":"
      << gnuplot_quote(l.name) << " with lines dt 2 lw 2 lc rgb '#444444' "
      << (l.label.empty() ? std::string("notitle") : "title " + gnuplot_quote(l.label));
  }
  g << "\nunset object\n";
}

void swashplate_panel(std::ostream& g, const Run& r) {
  g << "set ylabel 'swashplate (deg)'\nplot ";
  const std::pair<const char*, const char*> cols[] = {{"swashplate_collective_deg", "collective"},
                                                      {"swashplate_cyclic_cos_deg", "cyclic cos"},
                                                      {"swashplate_cyclic_sin_deg", "cyclic sin"}};
  int k = 0;
  for (const auto& [name, label] : cols) {
    g << (k == 0 ? "" : ", \\\n     ") << using_xy(col(r, "time_s"), col(r, name))
      << " with lines lw 1.5 lc rgb '" << color(k) << "' title " << gnuplot_quote(label);
    ++k;
  }
  g << "\n";
}

std::string hub_script(const Run& r, const std::string& stem, const fs::path& out_dir) {
  const bool gimbal = r.history.has_column("gimbal_tilt_deg");
  const bool swash = r.history.has_column("swashplate_collective_deg");
  std::ostringstream g;
  preamble(g, stem, 900, swash ? 820 : 480, "hub tilt vs time");
  g << "set multiplot layout " << (swash ? 2 : 1) << ",1 title "
    << title_expr(r, std::string(gimbal ? "gimbal tilt" : "teeter angle") +
                         "; dashed: restraint where engaged; shaded: restraint contact")
    << "\n";
  if (!swash) g << "set xlabel 'time (s)'\n";
  tilt_panel(g, r, out_dir, gimbal);
  if (swash) {
    g << "set xlabel 'time (s)'\n";
    swashplate_panel(g, r);
  }
  g << "unset multiplot\n";
  return g.str();
}

// ---------------------------------------------------------------- drawing

/// One plot to write: its stem, caption and script.
struct Pending {
  std::string stem, title;
  std::function<std::string()> script;
};

std::vector<Pending> plans(const Run& r, const fs::path& out_dir) {
  const std::string clearance =
      r.clearance_pct_R > 0.0
          ? "; dashed: the tip clearance (-" + shortest_number(r.clearance_pct_R) + " %R)"
          : "";
  std::vector<Pending> p{
      {"tip_vs_time", "Tip deflection of each blade against time (%R, positive up)" + clearance,
       [&r] { return tip_script(r, "tip_vs_time", false); }},
      {"tip_vs_speed", "Tip deflection of each blade against rotor speed" + clearance,
       [&r] { return tip_script(r, "tip_vs_speed", true); }}};
  if (r.history.has_column("flap_stop_contact_1") || r.history.has_column("lag_stop_contact_1")) {
    p.push_back({"hinge_angles",
                 "Hinge flap and lag angles; dashed: the stops where engaged; shaded: stop contact",
                 [&r, out_dir] { return hinge_script(r, "hinge_angles", out_dir); }});
  }
  p.push_back({"rotor_speed", "Rotor speed against time", [&r] {
                 return single_script(r, "rotor_speed", "rotor speed against time",
                                      "rotor speed (%NR)", col(r, "rotor_speed_pct"));
               }});
  p.push_back({"root_moments", "Blade root flap, lag and torsion moments against time",
               [&r] { return moments_script(r, "root_moments"); }});
  p.push_back({"rotor_torque", "Rotor aerodynamic torque against time", [&r] {
                 return single_script(r, "rotor_torque", "rotor aerodynamic torque against time",
                                      "aerodynamic torque (kN m, opposing rotation)",
                                      "(column(" + col(r, "rotor_aero_torque_N_m") + ") * 0.001)");
               }});
  if (r.history.has_column("gimbal_tilt_deg") || r.history.has_column("teeter_deg")) {
    p.push_back({"hub_tilt", "Hub tilt against time; dashed: the restraint; shaded: its contact",
                 [&r, out_dir] { return hub_script(r, "hub_tilt", out_dir); }});
  }
  return p;
}

/// gnuplot is on PATH: one note instead of one per plot when not (a gnuplot
/// that fails is noted per plot by draw_plot).
bool gnuplot_found(const fs::path& dir) {
  return run_process({"gnuplot", {"--version"}, dir, {}, {}}).outcome !=
         ProcessResult::Outcome::kNotFound;
}

}  // namespace

void remove_run_plots(const fs::path& dir) {
  std::vector<fs::path> files{dir / kStops, dir / kRestraint};
  for (const char* stem : kStems) {
    for (const char* tail : {".gp", ".svg", "_gnuplot.log"})
      files.push_back(dir / (stem + std::string(tail)));
  }
  remove_stale_files(files);
}

std::vector<Plot> write_run_plots(const fs::path& run_dir, const fs::path& out_dir,
                                  const std::string& command, std::ostream& err) {
  const Run r = read_run(run_dir);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw OutputError("cannot create " + out_dir.string() + ": " + ec.message());
  if (!fs::equivalent(run_dir, out_dir, ec)) {
    write_file_atomic(out_dir / kHistory, r.history_text);
  }
  remove_run_plots(out_dir);
  std::vector<Plot> plots;
  for (const Pending& p : plans(r, out_dir)) {
    write_file_atomic(out_dir / (p.stem + ".gp"), p.script());
    plots.push_back({p.stem, p.title, false});
  }
  if (!gnuplot_found(out_dir)) {
    err << "bladesail " << command << ": gnuplot not found: the plots are not drawn; install "
        << "gnuplot-nox, then run `gnuplot NAME.gp` in " << out_dir.string() << "\n";
    return plots;
  }
  for (Plot& p : plots) p.drawn = draw_plot(out_dir, p.stem + ".gp", p.stem + ".svg", command, err);
  return plots;
}

}  // namespace bladesail::report
