#include "aero/airfoil.hpp"

#include <algorithm>
#include <cmath>

#include "core/csv_table.hpp"
#include "core/error.hpp"
#include "core/json_file.hpp"
#include "core/units.hpp"

namespace bladesail::aero {

using nlohmann::json;

double wrap_angle(double rad) {
  if (rad > -units::kPi && rad <= units::kPi) return rad;  // already wrapped: exact
  constexpr double kTwoPi = 2.0 * units::kPi;
  double a = std::fmod(rad + units::kPi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  const double w = a - units::kPi;
  return w == -units::kPi ? units::kPi : w;
}

double Coefficients::cn(double alpha_rad) const {
  return cl * std::cos(alpha_rad) + cd * std::sin(alpha_rad);
}
double Coefficients::cc(double alpha_rad) const {
  return cl * std::sin(alpha_rad) - cd * std::cos(alpha_rad);
}

AirfoilTable::AirfoilTable(std::vector<double> alpha_deg, std::vector<double> cl,
                           std::vector<double> cd, std::vector<double> cm, const std::string& label)
    : alpha_deg_(std::move(alpha_deg)), cl_(std::move(cl)), cd_(std::move(cd)), cm_(std::move(cm)) {
  const std::size_t n = alpha_deg_.size();
  auto fail = [&](const std::string& what) { throw InputError(label, "", what); };
  if (n < 3 || cl_.size() != n || cd_.size() != n || cm_.size() != n) {
    fail("an airfoil table needs at least 3 rows with alpha_deg, cl, cd and cm");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(alpha_deg_[i]) || !std::isfinite(cl_[i]) || !std::isfinite(cd_[i]) ||
        !std::isfinite(cm_[i])) {
      fail("row " + std::to_string(i + 1) + ": every value must be a finite number");
    }
    if (i > 0 && !(alpha_deg_[i] > alpha_deg_[i - 1])) {
      fail("alpha_deg must increase strictly (row " + std::to_string(i + 1) + ")");
    }
  }
  if (alpha_deg_.front() != -180.0 || alpha_deg_.back() != 180.0) {
    fail("alpha_deg must run from exactly -180 to 180 (a 360 deg table)");
  }
  constexpr double kTol = 1e-9;
  if (std::abs(cl_.front() - cl_.back()) > kTol || std::abs(cd_.front() - cd_.back()) > kTol ||
      std::abs(cm_.front() - cm_.back()) > kTol) {
    fail("cl, cd and cm must be equal at -180 and 180 deg (the table is periodic)");
  }
  build_index();
}

double AirfoilTable::min_cd() const {
  return cd_.empty() ? 0.0 : *std::min_element(cd_.begin(), cd_.end());
}

void AirfoilTable::build_index() {
  const std::size_t n = alpha_deg_.size();
  segments_.resize(n - 1);
  double narrowest = 360.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double width = alpha_deg_[i + 1] - alpha_deg_[i];
    segments_[i] = {
        alpha_deg_[i],       1.0 / width,        cl_[i], cd_[i], cm_[i], cl_[i + 1] - cl_[i],
        cd_[i + 1] - cd_[i], cm_[i + 1] - cm_[i]};
    narrowest = std::min(narrowest, width);
  }
  // Cells no wider than the narrowest segment (capped for pathological tables:
  // the look-up then walks a few segments, still exact).
  const double cells = std::clamp(std::ceil(360.0 / narrowest), 1.0, 65536.0);
  cells_per_deg_ = cells / 360.0;
  cell_segment_.resize(static_cast<std::size_t>(cells));
  std::size_t i = 0;
  for (std::size_t c = 0; c < cell_segment_.size(); ++c) {
    const double left = -180.0 + static_cast<double>(c) / cells_per_deg_;
    while (i + 1 < n - 1 && alpha_deg_[i + 1] <= left) ++i;
    cell_segment_[c] = static_cast<std::uint32_t>(i);
  }
}

AirfoilTable::Bracket AirfoilTable::bracket_deg(double a) const {
  // Guess from the cell, then step to the last node <= a: the segment a binary
  // search finds. t uses the precomputed 1/width (equal to the division up to
  // rounding; exact at the nodes, where t = 0).
  double cell = (a + 180.0) * cells_per_deg_;
  const double last = static_cast<double>(cell_segment_.size() - 1);
  if (!(cell >= 0.0)) cell = 0.0;  // also NaN: the interpolation then yields NaN
  if (cell > last) cell = last;
  std::size_t i = cell_segment_[static_cast<std::size_t>(static_cast<int>(cell))];
  const std::size_t last_segment = segments_.size() - 1;
  while (i < last_segment && segments_[i + 1].alpha_deg <= a) ++i;
  while (i > 0 && segments_[i].alpha_deg > a) --i;
  const Segment& s = segments_[i];
  return {i, (a - s.alpha_deg) * s.per_deg};
}

Coefficients AirfoilTable::at(const Bracket& b) const {
  const Segment& s = segments_[b.i];
  return {s.cl + b.t * s.dcl, s.cd + b.t * s.dcd, s.cm + b.t * s.dcm};
}

namespace {
AirfoilTable from_table(const CsvTable& t) {
  return AirfoilTable(t.column("alpha_deg"), t.column("cl"), t.column("cd"), t.column("cm"),
                      t.label());
}
}  // namespace

AirfoilTable AirfoilTable::read_csv(const std::filesystem::path& file) {
  return from_table(CsvTable::read(file));
}

AirfoilTable AirfoilTable::parse_csv(const std::string& text, const std::string& label) {
  return from_table(CsvTable::parse(text, label));
}

Coefficients AirfoilTable::at(double alpha_rad) const {
  return at(bracket_deg(wrap_angle(alpha_rad) * units::kRadToDeg));
}

namespace {

/// Zero of cn near α = 0 (bisection on [−10°, 10°]); 0 if cn does not change sign.
double fit_alpha0(const AirfoilTable& t) {
  double lo = units::deg(-10.0), hi = units::deg(10.0);
  auto cn = [&](double a) { return t.at(a).cn(a); };
  if (cn(lo) * cn(hi) > 0.0) return 0.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (cn(lo) * cn(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

/// Least-squares slope of cn through (α0, 0) over α0 ± 5°, sampled every 0.5°.
double fit_cn_alpha(const AirfoilTable& t, double alpha0) {
  double num = 0.0, den = 0.0;
  for (int k = -10; k <= 10; ++k) {
    const double da = units::deg(0.5 * k);
    const double a = alpha0 + da;
    num += da * t.at(a).cn(a);
    den += da * da;
  }
  return num / den;
}

}  // namespace

Airfoil::Airfoil(std::string name, AirfoilTable clean, std::optional<AirfoilTable> spoiler,
                 LbConstants lb, bool fit_cn_alpha_flag, bool fit_alpha0_flag)
    : name_(std::move(name)), clean_(std::move(clean)), spoiler_(std::move(spoiler)), lb_(lb) {
  spoiler_same_nodes_ = spoiler_ && spoiler_->alpha_deg() == clean_.alpha_deg();
  friction_cd_ = std::max(clean_.min_cd(), 0.0);
  if (fit_alpha0_flag) lb_.alpha0_rad = fit_alpha0(clean_);
  if (fit_cn_alpha_flag) lb_.cn_alpha_per_rad = fit_cn_alpha(clean_, lb_.alpha0_rad);
  if (!(lb_.cn_alpha_per_rad > 0.0)) {
    throw InputError(name_, "/leishman_beddoes",
                     "the normal-force slope must be positive (fitted or given)");
  }
}

Coefficients Airfoil::at(double alpha_rad, double spoiler_fraction) const {
  const AirfoilTable::Bracket b = clean_.bracket_deg(wrap_angle(alpha_rad) * units::kRadToDeg);
  const Coefficients c = clean_.at(b);
  const double s = std::clamp(spoiler_fraction, 0.0, 1.0);
  if (!spoiler_ || s == 0.0) return c;
  const Coefficients d = spoiler_same_nodes_ ? spoiler_->at(b) : spoiler_->at(alpha_rad);
  return {c.cl + s * (d.cl - c.cl), c.cd + s * (d.cd - c.cd), c.cm + s * (d.cm - c.cm)};
}

namespace {

using namespace schema;

Node dimless(std::string doc) { return number(std::move(doc)).dimensionless(); }

Node make_lb_schema() {
  const LbConstants d;
  return object(
      "Leishman–Beddoes constants (time constants in semichords travelled, s = 2Ut/c). "
      "Defaults: NACA 0012 at M = 0.3 (Leishman & Crouse 1989).",
      {
          optional_absent("cn_alpha_per_rad", number("Normal-force slope.").positive(),
                          "fitted from the clean table over α0 ± 5°"),
          optional_absent("alpha0_deg", number("Zero-lift angle."),
                          "the zero of the clean table's cn near 0°"),
          optional("cn1", dimless("Critical lagged normal force (LE separation onset).").positive(),
                   d.cn1),
          optional("t_p", dimless("Pressure lag time constant.").positive(), d.t_p),
          optional("t_f", dimless("Separation-point lag time constant.").positive(), d.t_f),
          optional("t_v", dimless("Vortex lift decay time constant.").positive(), d.t_v),
          optional("t_vl", dimless("Vortex travel time over the chord.").positive(), d.t_vl),
          optional("k0", dimless("Centre-of-pressure law: offset."), d.k0),
          optional("k1", dimless("Centre-of-pressure law: separation term."), d.k1),
          optional("k2", dimless("Centre-of-pressure law: moment-break shape."), d.k2),
          optional("eta", dimless("Chord force recovery factor.").in_range(0.0, 1.0), d.eta),
          optional("a1", dimless("Compressible indicial amplitude A1.").in_range(0.0, 1.0), d.a1),
          optional("b1", dimless("Compressible indicial exponent b1.").positive(), d.b1),
          optional("a2", dimless("Compressible indicial amplitude A2.").in_range(0.0, 1.0), d.a2),
          optional("b2", dimless("Compressible indicial exponent b2.").positive(), d.b2),
          optional("a1_incompressible", dimless("Wagner (R.T. Jones) amplitude.").in_range(0, 1),
                   d.a1_inc),
          optional("b1_incompressible", dimless("Wagner (R.T. Jones) exponent.").positive(),
                   d.b1_inc),
          optional("a2_incompressible", dimless("Wagner (R.T. Jones) amplitude.").in_range(0, 1),
                   d.a2_inc),
          optional("b2_incompressible", dimless("Wagner (R.T. Jones) exponent.").positive(),
                   d.b2_inc),
          optional("mach_incompressible",
                   dimless("Below this Mach number the incompressible constants are used.")
                       .in_range(0.0, 1.0),
                   d.mach_incompressible),
          optional("mach_compressible",
                   dimless("Above this Mach number the compressible constants are used.")
                       .in_range(0.0, 1.0),
                   d.mach_compressible),
      });
}

Node make_airfoil_schema() {
  Node root = object(
      "An airfoil: 360° static tables, unsteady-model constants, optional spoiler table.",
      {
          required("kind", choice("File kind.", {"airfoil"})),
          required("name", string("Name shown in results.")),
          required(
              "table",
              path("Clean 360° table (CSV, alpha_deg, cl, cd, cm).").refers_to("airfoil_table")),
          optional_absent("spoiler_table",
                          path("Table with the spoiler fully deployed (same format).")
                              .refers_to("airfoil_table"),
                          "no spoiler: a deployment fraction is ignored"),
          optional("leishman_beddoes", make_lb_schema(), json::object()),
          optional_absent("max_mach",
                          dimless("Highest Mach number the tables hold for (their test "
                                  "conditions). A case whose advancing tip goes faster runs "
                                  "with a warning.")
                              .positive(),
                          "the tables' Mach range is not checked"),
          optional_absent("sources",
                          map_of(string("Where the value came from."),
                                 "Provenance notes, keyed by JSON pointer."),
                          "no notes"),
      });
  root.check(Check{"mach_incompressible < mach_compressible",
                   [](const json& v, const std::string&, const Report& report) {
                     if (!v.contains("leishman_beddoes")) return;
                     const json& lb = v["leishman_beddoes"];
                     const double lo = lb.value("mach_incompressible", 0.1);
                     const double hi = lb.value("mach_compressible", 0.3);
                     if (!(lo < hi)) {
                       report.add("/leishman_beddoes/mach_compressible",
                                  "expected a value above mach_incompressible");
                     }
                   }});
  return root;
}

}  // namespace

const schema::Node& airfoil_schema() {
  static const schema::Node kSchema = make_airfoil_schema();
  return kSchema;
}

Airfoil airfoil_from_json(const json& j, const std::filesystem::path& base_dir,
                          const std::string& label) {
  (void)label;
  std::vector<SourceFile> source_files;
  auto read_table = [&](const char* key) {
    const CsvTable t = CsvTable::read((base_dir / j[key].get<std::string>()).lexically_normal());
    source_files.push_back(t.source());
    return from_table(t);
  };
  const AirfoilTable clean = read_table("table");
  std::optional<AirfoilTable> spoiler;
  if (j.contains("spoiler_table")) spoiler = read_table("spoiler_table");
  const json& l = j["leishman_beddoes"];
  LbConstants c;
  const bool fit_slope = !l.contains("cn_alpha_per_rad");
  const bool fit_zero = !l.contains("alpha0_deg");
  if (!fit_slope) c.cn_alpha_per_rad = l["cn_alpha_per_rad"].get<double>();
  if (!fit_zero) c.alpha0_rad = units::deg(l["alpha0_deg"].get<double>());
  c.cn1 = l["cn1"];
  c.t_p = l["t_p"];
  c.t_f = l["t_f"];
  c.t_v = l["t_v"];
  c.t_vl = l["t_vl"];
  c.k0 = l["k0"];
  c.k1 = l["k1"];
  c.k2 = l["k2"];
  c.eta = l["eta"];
  c.a1 = l["a1"];
  c.b1 = l["b1"];
  c.a2 = l["a2"];
  c.b2 = l["b2"];
  c.a1_inc = l["a1_incompressible"];
  c.b1_inc = l["b1_incompressible"];
  c.a2_inc = l["a2_incompressible"];
  c.b2_inc = l["b2_incompressible"];
  c.mach_incompressible = l["mach_incompressible"];
  c.mach_compressible = l["mach_compressible"];
  Airfoil airfoil(j["name"].get<std::string>(), clean, spoiler, c, fit_slope, fit_zero);
  airfoil.source_files = std::move(source_files);
  airfoil.document = j;
  if (j.contains("max_mach")) airfoil.max_mach = j["max_mach"].get<double>();
  return airfoil;
}

Airfoil load_airfoil(const std::filesystem::path& file) {
  const JsonInput in = read_json_input(file);
  const schema::Context context = schema::context_for_file(file);
  const json completed = schema::complete(in.value, airfoil_schema(), context);
  Airfoil airfoil = airfoil_from_json(completed, context.base_dir, file.string());
  airfoil.source_files.insert(airfoil.source_files.begin(), in.source);
  return airfoil;
}

}  // namespace bladesail::aero
