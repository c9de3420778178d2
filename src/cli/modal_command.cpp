// `bladesail modal ROTOR.json`: natural frequencies vs rotor speed (fan diagram).
// Each speed's modes are listed sorted by frequency, and followed across the
// speeds as tracks (structure/mode_tracking.hpp: the mode whose shape matches
// best by MAC continues a track), so that crossing flap and lag branches keep
// their family. The tracking uses kExtraModes more modes than reported, so a
// reported branch whose frequency rises past its neighbours stays in the window.
// With --out DIR: DIR/fan.csv (one column pair per track), DIR/fan.gp (the
// gnuplot script) and, where gnuplot is installed, DIR/fan.svg.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/long_run.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/quoting.hpp"
#include "core/units.hpp"
#include "report/gnuplot.hpp"
#include "rotor/rotor.hpp"
#include "structure/blade_model.hpp"
#include "structure/mode_tracking.hpp"
#include "structure/modes.hpp"

namespace bladesail::cli {

namespace {

using Json = nlohmann::ordered_json;  // keys in the documented order
namespace fs = std::filesystem;

/// Modes computed beyond --modes for the tracking (see the file comment).
constexpr int kExtraModes = 4;
/// A track step whose MAC falls below this is reported ambiguous.
constexpr double kAmbiguousMac = 0.5;

struct ModalOptions {
  std::string rotor;
  std::vector<double> speeds_pct{0, 25, 50, 100};
  int modes = 6;
  std::string root;  // "" = the hub's natural root condition
  double collective_deg = 0.0;
  bool json = false;
  std::string out;
};

structure::RootCondition root_condition(const ModalOptions& o, const structure::BladeModel& m,
                                        bool coupled_hub) {
  if (o.root == "clamped" || (o.root.empty() && coupled_hub)) {
    return structure::RootCondition::kClamped;
  }
  if (o.root.empty()) return structure::natural_root(m);
  if (o.root == "cantilevered") return structure::RootCondition::kCantilevered;
  if (m.hub_type() != rotor::HubType::kArticulated) {
    throw InputError(o.rotor, "/hub/type",
                     "--root hinged needs an articulated hub; this rotor's blades are "
                     "cantilevered (use --root cantilevered)");
  }
  return structure::RootCondition::kHinged;
}

Json mode_json(double omega, double frequency, structure::ModeType type) {
  Json j{{"frequency_rad_per_s", frequency},
         {"frequency_hz", frequency / (2.0 * units::kPi)},
         {"frequency_per_rev", nullptr},
         {"type", structure::to_string(type)}};
  if (omega > 0.0) j["frequency_per_rev"] = frequency / omega;
  return j;
}

/// The sorted modes of one speed, each with its track id (1-based; null for
/// a mode no reported track follows there).
Json speed_json(double pct, double omega, const structure::ModeSet& set, int reported,
                const std::vector<structure::ModeTrack>& tracks, std::size_t speed) {
  Json modes = Json::array();
  for (int k = 0; k < std::min(reported, set.count()); ++k) {
    Json m = mode_json(omega, set.frequencies_rad_per_s(k), set.types[k]);
    m["track"] = nullptr;
    for (std::size_t t = 0; t < tracks.size(); ++t) {
      if (tracks[t].mode_index[speed] == k) m["track"] = t + 1;
    }
    modes.push_back(m);
  }
  return {{"rotor_speed_pct", pct}, {"rotor_speed_rad_per_s", omega}, {"modes", modes}};
}

Json track_json(std::size_t id, const structure::ModeTrack& t, const std::vector<double>& omegas) {
  Json f = Json::array(), per_rev = Json::array(), mac = Json::array(), types = Json::array();
  for (std::size_t i = 0; i < omegas.size(); ++i) {
    f.push_back(t.frequencies_rad_per_s[i]);
    per_rev.push_back(omegas[i] > 0.0 ? Json(t.frequencies_rad_per_s[i] / omegas[i]) : Json());
    mac.push_back(t.mac[i]);
    types.push_back(structure::to_string(t.types[i]));
  }
  return {{"track", id},
          {"family", structure::to_string(t.family)},
          {"ambiguous", t.ambiguous},
          {"frequencies_rad_per_s", f},
          {"frequencies_per_rev", per_rev},
          {"mac", mac},
          {"types", types}};
}

Json fan_diagram(const ModalOptions& o, const rotor::Rotor& rotor,
                 const structure::BladeModel& model, structure::RootCondition root) {
  std::vector<structure::ModeSet> sets;
  std::vector<double> omegas;
  for (const double pct : o.speeds_pct) {
    omegas.push_back(model.full_speed_rad_per_s() * pct / 100.0);
    sets.push_back(structure::compute_modes(model, omegas.back(), root, o.modes + kExtraModes));
  }
  const int reported = std::min(o.modes, sets.front().count());
  const std::vector<structure::ModeTrack> tracks =
      structure::track_modes(sets, model.mass(), reported, kAmbiguousMac);
  Json speeds = Json::array(), tracks_json = Json::array();
  for (std::size_t i = 0; i < sets.size(); ++i) {
    speeds.push_back(speed_json(o.speeds_pct[i], omegas[i], sets[i], reported, tracks, i));
  }
  for (std::size_t t = 0; t < tracks.size(); ++t) {
    tracks_json.push_back(track_json(t + 1, tracks[t], omegas));
  }
  return {{"rotor", rotor.name},
          {"root", structure::to_string(root)},
          {"elements", model.elements()},
          {"full_speed_rad_per_s", model.full_speed_rad_per_s()},
          {"speeds", speeds},
          {"tracking",
           {{"criterion", "mass-weighted MAC"},
            {"ambiguous_below", kAmbiguousMac},
            {"extra_modes", kExtraModes}}},
          {"tracks", tracks_json}};
}

void print_modes(const Json& fan, std::ostream& out) {
  out << "  %NR   Omega rad/s  mode  type         rad/s          Hz      per rev  track\n";
  for (const auto& s : fan["speeds"]) {
    int k = 0;
    for (const auto& m : s["modes"]) {
      out << std::fixed << std::setprecision(1) << std::setw(6)
          << s["rotor_speed_pct"].get<double>() << std::setprecision(3) << std::setw(14)
          << s["rotor_speed_rad_per_s"].get<double>() << std::setw(6) << ++k << "  " << std::left
          << std::setw(8) << m["type"].get<std::string>() << std::right << std::setw(12)
          << m["frequency_rad_per_s"].get<double>() << std::setw(12)
          << m["frequency_hz"].get<double>();
      if (m["frequency_per_rev"].is_null()) {
        out << std::setw(13) << "-";
      } else {
        out << std::setw(13) << m["frequency_per_rev"].get<double>();
      }
      out << std::setw(7) << (m["track"].is_null() ? std::string("-") : m["track"].dump()) << "\n";
    }
  }
}

/// The tracks: one row each, its family and frequency (rad/s) per speed.
void print_tracks(const Json& fan, std::ostream& out) {
  out << "tracks (modes followed by shape, MAC; rad/s per speed):\n  track  family ";
  for (const auto& s : fan["speeds"]) {
    out << std::setw(10) << std::setprecision(1) << s["rotor_speed_pct"].get<double>();
  }
  out << "  %NR\n";
  for (const auto& t : fan["tracks"]) {
    out << std::setw(7) << t["track"].get<int>() << "  " << std::left << std::setw(7)
        << t["family"].get<std::string>() << std::right << std::setprecision(3);
    for (const auto& f : t["frequencies_rad_per_s"]) out << std::setw(10) << f.get<double>();
    if (t["ambiguous"].get<bool>()) {
      out << "  ambiguous: a step's MAC below " << fan["tracking"]["ambiguous_below"].dump();
    }
    out << "\n";
  }
}

void print_table(const Json& fan, std::ostream& out) {
  out << fan["rotor"].get<std::string>() << ": " << fan["root"].get<std::string>() << " root, "
      << fan["elements"].get<int>() << " elements\n";
  print_modes(fan, out);
  print_tracks(fan, out);
}

// DIR/fan.csv: one row per speed, frequency (rad/s) and family per track.
void write_csv(const Json& fan, const fs::path& dir) {
  AtomicFile file(dir / "fan.csv");
  std::ostream& csv = file.stream();
  // A comment line gnuplot and spreadsheet readers skip; the name as one
  // CSV field (an input text: no bare comma or quote).
  csv << "# bladesail modal: " << csv_field(fan["rotor"].get<std::string>()) << ", "
      << fan["root"].get<std::string>() << " root\n";
  csv << "rotor_speed_pct,rotor_speed_rad_per_s";
  for (std::size_t k = 1; k <= fan["tracks"].size(); ++k) {
    csv << ",track" << k << "_rad_per_s,track" << k << "_family";
  }
  csv << "\n";
  for (std::size_t i = 0; i < fan["speeds"].size(); ++i) {
    const Json& s = fan["speeds"][i];
    csv << shortest_number(s["rotor_speed_pct"].get<double>()) << ","
        << shortest_number(s["rotor_speed_rad_per_s"].get<double>());
    for (const auto& t : fan["tracks"]) {
      csv << "," << shortest_number(t["frequencies_rad_per_s"][i].get<double>()) << ","
          << t["family"].get<std::string>();
    }
    csv << "\n";
  }
  file.commit();
}

constexpr int kPoints[6] = {7, 5, 9, 11, 13, 15};  // filled circle, square, triangles ...

const char* family_color(const std::string& family) {
  if (family == "flap") return "#1f77b4";
  if (family == "lag") return "#d62728";
  return "#2ca02c";  // torsion
}

/// The axes of DIR/fan.gp up to its `plot` command: %NR to `x_max`, Hz, the
/// title (the rotor name, an input text, through gnuplot_quote) and the labels
/// of the 1/rev ... `revs`/rev lines.
void fan_preamble(std::ostream& g, const Json& fan, double x_max, int revs) {
  g << "# Fan diagram written by `bladesail modal`; edit and re-run in this folder:\n"
       "#   gnuplot fan.gp\n"
       "# fan.csv: per rotor speed, each track's frequency (rad/s) and family.\n"
       "set terminal svg size 900,640 dynamic noenhanced font 'Helvetica,12' "
       "background '#ffffff'\n"
       "set output 'fan.svg'\n"
       "set datafile separator ','\n"
       "set datafile commentschars '#'\n"
       "omega_full = "
    << fan["full_speed_rad_per_s"].get<double>() << "  # rad/s at 100 %NR\n"
    << "set xrange [0:" << x_max << "]\n"
    << "set yrange [0:*]\n"
       "set xlabel 'rotor speed (%NR)'\n"
       "set ylabel 'natural frequency (Hz)'\n"
       "set grid lc rgb '#dddddd'\n"
       "set key outside right top\n"
       "set title "
    << gnuplot_quote(fan["rotor"].get<std::string>()) << " . \"\\n\" . "
    << gnuplot_quote("fan diagram, " + fan["root"].get<std::string>() + " root; dashed: 1/rev to " +
                     std::to_string(revs) + "/rev")
    << "\n";
  for (int n = 1; n <= revs; ++n) {
    g << "set label '" << n << "/rev' at " << x_max << ", " << n << " * omega_full * " << x_max
      << " / 100 / (2 * pi) left offset 0.5,0 font ',9' tc rgb '#777777'\n";
  }
}

/// DIR/fan.gp: the tracks in Hz against %NR, coloured by family, over the
/// 1/rev ... N/rev lines (N: the highest track frequency over Ω at the top
/// speed, rounded up, at most 12).
std::string fan_script(const Json& fan) {
  double top_pct = 0.0, top_f = 0.0;
  for (const auto& s : fan["speeds"]) {
    top_pct = std::max(top_pct, s["rotor_speed_pct"].get<double>());
  }
  for (const auto& t : fan["tracks"]) {
    for (const auto& f : t["frequencies_rad_per_s"]) top_f = std::max(top_f, f.get<double>());
  }
  const double x_max = top_pct > 0.0 ? top_pct : 100.0;
  const double top_omega = fan["full_speed_rad_per_s"].get<double>() * x_max / 100.0;
  const int revs = std::clamp(static_cast<int>(std::ceil(top_f / top_omega)), 1, 12);
  std::ostringstream g;
  g << std::setprecision(10);
  fan_preamble(g, fan, x_max, revs);
  g << "plot ";
  for (int n = 1; n <= revs; ++n) {
    g << n << " * omega_full * x / 100 / (2 * pi) with lines dt 2 lc rgb '#999999' "
      << (n == 1 ? "title 'N/rev'" : "notitle") << ", \\\n     ";
  }
  for (std::size_t k = 0; k < fan["tracks"].size(); ++k) {
    const std::string family = fan["tracks"][k]["family"].get<std::string>();
    g << "'fan.csv' using 1:($" << 2 * k + 3 << " / (2 * pi)) with linespoints pt "
      << kPoints[k % 6] << " ps 0.6 lc rgb '" << family_color(family) << "' title "
      << gnuplot_quote("track " + std::to_string(k + 1) + " (" + family + ")")
      << (k + 1 < fan["tracks"].size() ? ", \\\n     " : "\n");
  }
  return g.str();
}

/// Writes fan.csv and fan.gp in `dir`, then draws fan.svg (a note on err if
/// gnuplot cannot: the script stays for the user to run).
void write_fan_files(const Json& fan, const fs::path& dir, std::ostream& err) {
  remove_stale_files({dir / "fan.svg", dir / "fan_gnuplot.log"});
  write_csv(fan, dir);
  write_file_atomic(dir / "fan.gp", fan_script(fan));
  (void)report::draw_plot(dir, "fan.gp", "fan.svg", "modal", err);
}

int run_modal(const ModalOptions& o, const Streams& io) {
  for (std::size_t i = 0; i < o.speeds_pct.size(); ++i) {
    const double pct = o.speeds_pct[i];
    if (!(pct >= 0.0 && pct <= 200.0)) {
      throw InputError("", "--speeds-pct", "expected speeds in [0, 200] %NR");
    }
    if (i > 0 && !(pct > o.speeds_pct[i - 1])) {
      throw InputError("", "--speeds-pct",
                       "expected ascending speeds (the modes are tracked from each speed to "
                       "the next)");
    }
  }
  const rotor::Rotor rotor = rotor::load_rotor(o.rotor);
  if (!o.out.empty()) prepare_output_dir(o.out, "--out");
  structure::StructureOptions so;
  so.collective_rad = units::deg(o.collective_deg);
  // A teetering or gimballed rotor's blade: clamped to its yoke, with its
  // hinge on the rotor axis (the elastic modes its transient uses).
  const bool coupled = rotor.hub.coupled.has_value();
  const rotor::Rotor blade = coupled ? structure::coupled_blade_rotor(rotor) : rotor;
  std::unique_ptr<structure::BladeModel> model;
  try {
    model = std::make_unique<structure::BladeModel>(blade, so);
  } catch (const std::invalid_argument& e) {
    throw InputError("", "--collective-deg", e.what());
  }
  const Json fan = fan_diagram(o, rotor, *model, root_condition(o, *model, coupled));
  if (o.json) {
    io.out << fan.dump(2) << "\n";
  } else {
    print_table(fan, io.out);
  }
  for (const auto& t : fan["tracks"]) {
    if (t["ambiguous"].get<bool>()) {
      io.err << "bladesail modal: track " << t["track"].get<int>() << " ("
             << t["family"].get<std::string>()
             << ") is ambiguous: its shape changes too much between two speeds (MAC below "
             << kAmbiguousMac << "); add speeds in between\n";
    }
  }
  if (!o.out.empty()) write_fan_files(fan, o.out, io.err);
  return kExitOk;
}

}  // namespace

void add_modal_command(CLI::App& app, const Streams& io, Action& action) {
  auto o = std::make_shared<ModalOptions>();
  CLI::App* cmd = app.add_subcommand(
      "modal",
      "Natural frequencies vs rotor speed (fan diagram) of a rotor's blade: flap, lag and "
      "torsion modes of the finite element model at each speed, sorted by frequency, and "
      "followed across the speeds as tracks by their shapes (MAC).");
  cmd->add_option("rotor", o->rotor, "Rotor file (kind \"rotor\")")->required();
  cmd->add_option("--speeds-pct", o->speeds_pct, "Rotor speeds in %NR, ascending, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--modes", o->modes, "Number of modes per speed")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--root", o->root,
                  "Root condition: hinged (articulated, hinges free), cantilevered (flap "
                  "hinge held, as on the droop stop) or clamped (a teetering or gimballed "
                  "rotor's blade clamped to its yoke); default: hinged for articulated hubs, "
                  "clamped for teetering and gimballed ones, cantilevered otherwise")
      ->check(CLI::IsMember({"hinged", "cantilevered", "clamped"}));
  cmd->add_option("--collective-deg", o->collective_deg,
                  "Collective pitch added to the built-in twist (sets the structural flap-lag "
                  "coupling)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the fan diagram as JSON on stdout");
  cmd->add_option("--out", o->out,
                  "Also write DIR/fan.csv (the tracks), DIR/fan.gp and, with gnuplot, DIR/fan.svg");
  cmd->callback([&io, &action, o] { action = [&io, o] { return run_modal(*o, io); }; });
}

}  // namespace bladesail::cli
