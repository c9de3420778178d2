#include "environment/airwake_grid.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <utility>

#include "core/csv_table.hpp"
#include "core/input_file.hpp"

namespace bladesail::environment {

namespace {

/// Segment index i and weight t in [0, 1] of coordinate v on axis a; clamps
/// outside (the caller has decided whether that is allowed).
struct Bracket {
  std::size_t i = 0;
  double t = 0.0;
};

/// `nodes_per_m` > 0 (equally spaced axis): the segment is guessed from it and
/// corrected by at most a step or two, so the segment is the binary search's.
/// `per_segment`: 1 / length of each segment (t equals the division up to
/// rounding, and is exact at the nodes).
Bracket bracket(const std::vector<double>& a, double v, double nodes_per_m,
                const std::vector<double>& per_segment) {
  if (a.size() == 1) return {0, 0.0};
  if (v <= a.front()) return {0, 0.0};
  if (v >= a.back()) return {a.size() - 2, 1.0};
  std::size_t i = 0;
  if (nodes_per_m > 0.0) {  // front < v < back here: the guess is finite and >= 0
    const std::size_t last = a.size() - 2;
    i = std::min(static_cast<std::size_t>((v - a.front()) * nodes_per_m), last);
    while (i < last && a[i + 1] <= v) ++i;
    while (i > 0 && a[i] > v) --i;
  } else {
    const auto it = std::upper_bound(a.begin(), a.end(), v);
    i = static_cast<std::size_t>(it - a.begin()) - 1;
  }
  return {i, (v - a[i]) * per_segment[i]};
}

std::vector<double> per_segment(const std::vector<double>& a) {
  std::vector<double> out(a.size() > 1 ? a.size() - 1 : 0);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = 1.0 / (a[i + 1] - a[i]);
  return out;
}

/// Nodes per metre if the axis is equally spaced (to 1e-9 of a step), else 0.
double nodes_per_m(const std::vector<double>& a) {
  if (a.size() < 3) return 0.0;
  const double step = (a.back() - a.front()) / static_cast<double>(a.size() - 1);
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (std::abs(a[i + 1] - a[i] - step) > 1e-9 * step) return 0.0;
  }
  return 1.0 / step;
}

double wrap_deg(double d) {
  double w = std::fmod(d, 360.0);
  if (w < 0.0) w += 360.0;
  if (w >= 360.0) w -= 360.0;
  return w;
}

/// An integer >= 1 that an int holds (so the conversion to int is defined).
bool is_spot_number(double v) {
  return v >= 1.0 && v <= std::numeric_limits<int>::max() && v == std::floor(v);
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

// ---------------------------------------------------------------- AirwakeGrid

AirwakeGrid::AirwakeGrid(std::vector<double> x, std::vector<double> y, std::vector<double> z,
                         std::vector<NodeValues> values)
    : x_(std::move(x)), y_(std::move(y)), z_(std::move(z)), values_(std::move(values)) {
  assert(!x_.empty() && !y_.empty() && !z_.empty());
  assert(values_.size() == x_.size() * y_.size() * z_.size());
  nodes_per_m_ = {nodes_per_m(x_), nodes_per_m(y_), nodes_per_m(z_)};
  per_segment_ = {per_segment(x_), per_segment(y_), per_segment(z_)};
}

bool AirwakeGrid::contains(const Eigen::Vector3d& p) const {
  auto in = [](const std::vector<double>& a, double v) {
    return a.size() == 1 || (v >= a.front() && v <= a.back());
  };
  return in(x_, p.x()) && in(y_, p.y()) && in(z_, p.z());
}

template <std::size_t Count>
std::array<double, Count> AirwakeGrid::interpolate(const Eigen::Vector3d& p, OutOfGrid mode,
                                                   const std::string& label) const {
  if (mode == OutOfGrid::kError && !contains(p)) {
    throw InputError(label, "",
                     "point (" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) +
                         ") m of the ship frame lies outside the airwake grid x [" +
                         fmt(x_.front()) + ", " + fmt(x_.back()) + "], y [" + fmt(y_.front()) +
                         ", " + fmt(y_.back()) + "], z [" + fmt(z_.front()) + ", " +
                         fmt(z_.back()) + "] (out_of_grid = \"error\")");
  }
  const Bracket bx = bracket(x_, p.x(), nodes_per_m_[0], per_segment_[0]);
  const Bracket by = bracket(y_, p.y(), nodes_per_m_[1], per_segment_[1]);
  const Bracket bz = bracket(z_, p.z(), nodes_per_m_[2], per_segment_[2]);
  const std::size_t nx = x_.size(), ny = y_.size();
  const std::size_t dx = nx > 1 ? 1 : 0, dy = ny > 1 ? nx : 0, dz = z_.size() > 1 ? nx * ny : 0;
  const std::size_t base = (bz.i * ny + by.i) * nx + bx.i;
  // (1 − t)a + t b is exact at both ends, so nodes are reproduced exactly.
  std::array<double, Count> out{};
  for (std::size_t c = 0; c < Count; ++c) {
    auto lerp = [](double a, double b, double t) { return (1.0 - t) * a + t * b; };
    const double v00 = lerp(values_[base][c], values_[base + dx][c], bx.t);
    const double v10 = lerp(values_[base + dy][c], values_[base + dy + dx][c], bx.t);
    const double v01 = lerp(values_[base + dz][c], values_[base + dz + dx][c], bx.t);
    const double v11 = lerp(values_[base + dz + dy][c], values_[base + dz + dy + dx][c], bx.t);
    out[c] = lerp(lerp(v00, v10, by.t), lerp(v01, v11, by.t), bz.t);
  }
  return out;
}

AirwakeGrid::Sample AirwakeGrid::sample(const Eigen::Vector3d& p, OutOfGrid mode,
                                        const std::string& label) const {
  const std::array<double, 6> out = interpolate<6>(p, mode, label);
  return {Eigen::Vector3d(out[0], out[1], out[2]), Eigen::Vector3d(out[3], out[4], out[5])};
}

Eigen::Vector3d AirwakeGrid::sample_velocity(const Eigen::Vector3d& p, OutOfGrid mode,
                                             const std::string& label) const {
  const std::array<double, 3> out = interpolate<3>(p, mode, label);
  return {out[0], out[1], out[2]};
}

bool AirwakeGrid::same_nodes(const AirwakeGrid& o) const {
  return x_ == o.x_ && y_ == o.y_ && z_ == o.z_;
}

AirwakeGrid AirwakeGrid::blend(const AirwakeGrid& a, const AirwakeGrid& b, double w) {
  assert(a.same_nodes(b));
  std::vector<NodeValues> v(a.values_.size());
  for (std::size_t n = 0; n < v.size(); ++n) {
    for (std::size_t c = 0; c < 6; ++c) {
      v[n][c] = (1.0 - w) * a.values_[n][c] + w * b.values_[n][c];
    }
  }
  return AirwakeGrid(a.x_, a.y_, a.z_, std::move(v));
}

// ---------------------------------------------------------------- AirwakeDataSet

std::vector<int> AirwakeDataSet::spots() const {
  std::vector<int> s;
  for (const auto& e : entries) {
    if (s.empty() || s.back() != e.spot) s.push_back(e.spot);
  }
  return s;
}

std::vector<double> AirwakeDataSet::directions(int spot) const {
  std::vector<double> d;
  for (const auto& e : entries) {
    if (e.spot == spot) d.push_back(e.direction_deg);
  }
  return d;
}

AirwakeGrid AirwakeDataSet::for_direction(int spot, double direction_deg,
                                          const std::string& pointer) const {
  std::vector<const Entry*> list;
  for (const auto& e : entries) {
    if (e.spot == spot) list.push_back(&e);
  }
  if (list.empty()) {
    std::string have;
    for (int s : spots()) have += (have.empty() ? "" : ", ") + std::to_string(s);
    throw InputError(label, pointer,
                     "no data for landing spot " + std::to_string(spot) + " (spots: " + have + ")");
  }
  const double d = wrap_deg(direction_deg);
  if (list.size() == 1) {
    const double diff = std::abs(wrap_deg(d - list[0]->direction_deg + 180.0) - 180.0);
    if (diff > 1e-6) {
      throw InputError(label, pointer,
                       "spot " + std::to_string(spot) + " has data for one direction only (" +
                           fmt(list[0]->direction_deg) + " deg); cannot interpolate to " +
                           fmt(direction_deg) + " deg");
    }
    return list[0]->grid;
  }
  // Neighbours on the circle: the last direction <= d and the next one (wrapping).
  std::size_t hi = 0;
  while (hi < list.size() && list[hi]->direction_deg <= d) ++hi;
  const std::size_t lo = (hi + list.size() - 1) % list.size();
  hi %= list.size();
  const double d_lo = list[lo]->direction_deg;
  double span = list[hi]->direction_deg - d_lo;
  if (span <= 0.0) span += 360.0;
  double off = d - d_lo;
  if (off < 0.0) off += 360.0;
  const double w = off / span;
  if (w == 0.0) return list[lo]->grid;
  return AirwakeGrid::blend(list[lo]->grid, list[hi]->grid, w);
}

AirwakeDataSet build_data_set(const std::vector<AirwakeRecord>& records, const std::string& label,
                              bool three_dimensional, bool has_intensities,
                              std::vector<std::string> comments) {
  AirwakeDataSet data;
  data.label = label;
  data.three_dimensional = three_dimensional;
  data.has_intensities = has_intensities;
  data.comments = std::move(comments);
  auto line_of = [](const AirwakeRecord& r) {
    return r.line > 0 ? "line " + std::to_string(r.line) : std::string();
  };
  std::map<std::pair<int, double>, std::vector<const AirwakeRecord*>> groups;
  for (const auto& r : records) {
    if (r.spot < 1) throw InputError(label, line_of(r), "spot must be an integer >= 1");
    if (!(r.direction_deg >= 0.0 && r.direction_deg < 360.0)) {
      throw InputError(label, line_of(r),
                       "direction_deg must lie in [0, 360), got " + fmt(r.direction_deg));
    }
    groups[{r.spot, r.direction_deg}].push_back(&r);
  }
  if (groups.empty()) throw InputError(label, "", "no airwake records");
  for (const auto& [key, rows] : groups) {
    const std::string where =
        "spot " + std::to_string(key.first) + ", direction " + fmt(key.second) + " deg";
    std::vector<double> ax[3];
    for (const auto* r : rows) {
      ax[0].push_back(r->x);
      ax[1].push_back(r->y);
      ax[2].push_back(r->z);
    }
    for (auto& a : ax) {
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    const std::size_t nx = ax[0].size(), ny = ax[1].size(), nz = ax[2].size();
    if (rows.size() != nx * ny * nz) {
      throw InputError(label, line_of(*rows.front()),
                       where + ": " + std::to_string(rows.size()) + " nodes do not fill a " +
                           std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                           std::to_string(nz) +
                           " rectilinear grid (every combination of the distinct x, y, z values "
                           "must appear exactly once)");
    }
    std::vector<NodeValues> values(rows.size());
    std::vector<const AirwakeRecord*> seen(rows.size(), nullptr);
    for (const auto* r : rows) {
      auto index = [](const std::vector<double>& a, double v) {
        return static_cast<std::size_t>(std::lower_bound(a.begin(), a.end(), v) - a.begin());
      };
      const std::size_t n =
          (index(ax[2], r->z) * ny + index(ax[1], r->y)) * nx + index(ax[0], r->x);
      if (seen[n] != nullptr) {
        throw InputError(label, line_of(*r),
                         where + ": node (" + fmt(r->x) + ", " + fmt(r->y) + ", " + fmt(r->z) +
                             ") given twice (first at " + line_of(*seen[n]) + ")");
      }
      seen[n] = r;
      values[n] = r->values;
    }
    AirwakeDataSet::Entry e{key.first, key.second,
                            AirwakeGrid(ax[0], ax[1], ax[2], std::move(values))};
    if (!data.entries.empty() && data.entries.back().spot == e.spot &&
        !data.entries.back().grid.same_nodes(e.grid)) {
      throw InputError(label, line_of(*rows.front()),
                       where +
                           ": the grid differs from the other directions of the spot (all "
                           "directions of one spot must share one grid)");
    }
    data.entries.push_back(std::move(e));
  }
  return data;
}

// ---------------------------------------------------------------- CSV

namespace {

const char* const kValueColumns[6] = {"u_over_V",       "v_over_V",      "w_over_V",
                                      "intensity_long", "intensity_lat", "intensity_vert"};

}  // namespace

namespace {

AirwakeDataSet airwake_from_table(const CsvTable& t) {
  const std::string& label = t.label();
  for (const char* c :
       {"spot", "direction_deg", "x_m", "y_m", "u_over_V", "v_over_V", "w_over_V"}) {
    if (!t.has_column(c)) {
      throw InputError(label, "", std::string("missing column \"") + c + "\" of an airwake table");
    }
  }
  const bool three_d = t.has_column("z_m");
  int n_int = 0;
  for (int c = 3; c < 6; ++c) n_int += t.has_column(kValueColumns[c]) ? 1 : 0;
  if (n_int != 0 && n_int != 3) {
    throw InputError(label, "",
                     "give all three intensity columns (intensity_long, intensity_lat, "
                     "intensity_vert) or none");
  }
  const auto& lines = t.row_lines();
  std::vector<AirwakeRecord> records(t.rows());
  for (std::size_t i = 0; i < t.rows(); ++i) {
    AirwakeRecord& r = records[i];
    r.line = i < lines.size() ? lines[i] : 0;
    auto get = [&](const char* c) {
      const double v = t.column(c)[i];
      if (std::isnan(v)) {
        throw InputError(label, "line " + std::to_string(r.line),
                         std::string("empty cell in column \"") + c + "\"");
      }
      return v;
    };
    const double spot = get("spot");
    if (!is_spot_number(spot)) {
      throw InputError(label, "line " + std::to_string(r.line), "spot must be an integer >= 1");
    }
    r.spot = static_cast<int>(spot);
    r.direction_deg = get("direction_deg");
    r.x = get("x_m");
    r.y = get("y_m");
    r.z = three_d ? get("z_m") : 0.0;
    for (int c = 0; c < (n_int ? 6 : 3); ++c) r.values[c] = get(kValueColumns[c]);
  }
  AirwakeDataSet data = build_data_set(records, label, three_d, n_int == 3, t.comments());
  data.source = t.source();
  return data;
}

}  // namespace

AirwakeDataSet read_airwake_csv(const std::filesystem::path& file) {
  return airwake_from_table(CsvTable::read(file));
}

AirwakeDataSet parse_airwake_csv(const std::string& text, const std::string& label) {
  return airwake_from_table(CsvTable::parse(text, label));
}

void write_airwake_csv(const AirwakeDataSet& data, std::ostream& out) {
  for (const auto& c : data.comments) out << "# " << c << "\n";
  out << "spot,direction_deg,x_m,y_m" << (data.three_dimensional ? ",z_m" : "")
      << ",u_over_V,v_over_V,w_over_V"
      << (data.has_intensities ? ",intensity_long,intensity_lat,intensity_vert" : "") << "\n";
  const int nv = data.has_intensities ? 6 : 3;
  char buf[64];
  for (const auto& e : data.entries) {
    const auto& g = e.grid;
    for (std::size_t k = 0; k < g.z().size(); ++k) {
      for (std::size_t j = 0; j < g.y().size(); ++j) {
        for (std::size_t i = 0; i < g.x().size(); ++i) {
          out << e.spot << ',' << fmt(e.direction_deg) << ',' << fmt(g.x()[i]) << ','
              << fmt(g.y()[j]);
          if (data.three_dimensional) out << ',' << fmt(g.z()[k]);
          for (int c = 0; c < nv; ++c) {
            std::snprintf(buf, sizeof buf, ",%.4f", g.at(i, j, k)[c]);
            out << (std::string(buf) == ",-0.0000" ? ",0.0000" : buf);
          }
          out << '\n';
        }
      }
    }
  }
}

// ---------------------------------------------------------------- Tecplot

void write_airwake_tecplot(const AirwakeDataSet& data, std::ostream& out, TecplotPacking packing) {
  for (const auto& c : data.comments) out << "# " << c << "\n";
  out << "TITLE = \"bladesail airwake\"\nVARIABLES = \"x_m\", \"y_m\"";
  if (data.three_dimensional) out << ", \"z_m\"";
  out << ", \"u_over_V\", \"v_over_V\", \"w_over_V\"";
  if (data.has_intensities) out << ", \"intensity_long\", \"intensity_lat\", \"intensity_vert\"";
  out << "\n";
  const int nv = data.has_intensities ? 6 : 3;
  char buf[64];
  for (const auto& e : data.entries) {
    const auto& g = e.grid;
    const std::size_t nx = g.x().size(), ny = g.y().size(), nz = g.z().size();
    out << "ZONE T=\"spot " << e.spot << " direction " << fmt(e.direction_deg) << "\", I=" << nx
        << ", J=" << ny;
    if (data.three_dimensional) out << ", K=" << nz;
    out << ", ZONETYPE=ORDERED, DATAPACKING="
        << (packing == TecplotPacking::kPoint ? "POINT" : "BLOCK") << "\n";
    out << "AUXDATA spot=\"" << e.spot << "\"\nAUXDATA direction_deg=\"" << fmt(e.direction_deg)
        << "\"\n";
    auto value = [&](int var, std::size_t i, std::size_t j, std::size_t k) -> std::string {
      const int ncoord = data.three_dimensional ? 3 : 2;
      if (var == 0) return fmt(g.x()[i]);
      if (var == 1) return fmt(g.y()[j]);
      if (var == 2 && ncoord == 3) return fmt(g.z()[k]);
      std::snprintf(buf, sizeof buf, "%.4f", g.at(i, j, k)[var - ncoord]);
      return std::string(buf) == "-0.0000" ? "0.0000" : std::string(buf);
    };
    const int nvars = (data.three_dimensional ? 3 : 2) + nv;
    if (packing == TecplotPacking::kPoint) {
      for (std::size_t k = 0; k < nz; ++k)
        for (std::size_t j = 0; j < ny; ++j)
          for (std::size_t i = 0; i < nx; ++i) {
            for (int v = 0; v < nvars; ++v) out << (v ? " " : "") << value(v, i, j, k);
            out << "\n";
          }
    } else {
      for (int v = 0; v < nvars; ++v) {
        int col = 0;
        for (std::size_t k = 0; k < nz; ++k)
          for (std::size_t j = 0; j < ny; ++j)
            for (std::size_t i = 0; i < nx; ++i) {
              out << value(v, i, j, k) << (++col % 8 == 0 ? "\n" : " ");
            }
        if (col % 8 != 0) out << "\n";
      }
    }
  }
}

namespace {

struct Token {
  enum Kind { kWord, kString, kEquals, kGroup } kind;
  std::string text;
  std::size_t line;
};

std::vector<Token> tokenize(const std::string& text, const std::string& label,
                            std::vector<std::string>& comments) {
  std::vector<Token> tokens;
  std::size_t line = 1, i = 0;
  bool line_start = true;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
      line_start = true;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      ++i;
      continue;
    }
    if (c == '#' && line_start) {
      const std::size_t e = text.find('\n', i);
      std::string comment =
          text.substr(i + 1, e == std::string::npos ? std::string::npos : e - i - 1);
      const auto b = comment.find_first_not_of(' ');
      comments.push_back(b == std::string::npos ? "" : comment.substr(b));
      i = e == std::string::npos ? text.size() : e;
      continue;
    }
    line_start = false;
    if (c == '=') {
      tokens.push_back({Token::kEquals, "=", line});
      ++i;
    } else if (c == '"') {
      const std::size_t e = text.find('"', i + 1);
      if (e == std::string::npos)
        throw InputError(label, "line " + std::to_string(line), "unterminated string");
      tokens.push_back({Token::kString, text.substr(i + 1, e - i - 1), line});
      line += static_cast<std::size_t>(std::count(text.begin() + i, text.begin() + e, '\n'));
      i = e + 1;
    } else if (c == '(') {
      const std::size_t e = text.find(')', i);
      if (e == std::string::npos)
        throw InputError(label, "line " + std::to_string(line), "unbalanced \"(\"");
      tokens.push_back({Token::kGroup, text.substr(i + 1, e - i - 1), line});
      line += static_cast<std::size_t>(std::count(text.begin() + i, text.begin() + e, '\n'));
      i = e + 1;
    } else if (c == ')') {
      // Not a word character either: without this the word below would be
      // empty and the scan would never advance.
      throw InputError(label, "line " + std::to_string(line), "unbalanced \")\"");
    } else {
      std::size_t e = i;
      while (e < text.size() && std::string(" \t\r\n,=\"()").find(text[e]) == std::string::npos)
        ++e;
      tokens.push_back({Token::kWord, text.substr(i, e - i), line});
      i = e;
    }
  }
  return tokens;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool is_keyword(const Token& t) {
  if (t.kind != Token::kWord) return false;
  const std::string u = upper(t.text);
  return u == "TITLE" || u == "VARIABLES" || u == "ZONE" || u == "TEXT" || u == "GEOMETRY" ||
         u == "DATASETAUXDATA" || u == "FILETYPE";
}

/// A number in Tecplot notation (Fortran D exponents allowed).
bool parse_number(std::string s, double& v) {
  for (char& c : s) {
    if (c == 'd' || c == 'D') c = 'e';
  }
  if (s.find('*') != std::string::npos) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && !s.empty() && std::isfinite(v);
}

}  // namespace

AirwakeDataSet parse_airwake_tecplot(const std::string& text, const std::string& label) {
  std::vector<std::string> comments;
  const std::vector<Token> tok = tokenize(text, label, comments);
  auto fail = [&](std::size_t line, const std::string& why) -> void {
    throw InputError(label, line ? "line " + std::to_string(line) : "", why);
  };
  std::vector<std::string> vars;
  std::vector<AirwakeRecord> records;
  bool three_d = false, intensities = false;
  std::size_t p = 0;
  auto skip_equals = [&](const std::string& after) {
    if (p >= tok.size() || tok[p].kind != Token::kEquals) {
      fail(p < tok.size() ? tok[p].line : 0, "expected \"=\" after " + after);
    }
    ++p;
  };
  while (p < tok.size()) {
    const Token& t = tok[p];
    const std::string key = upper(t.text);
    if (t.kind == Token::kWord && key == "TITLE") {
      ++p;
      skip_equals("TITLE");
      ++p;
    } else if (t.kind == Token::kWord && key == "FILETYPE") {
      ++p;
      skip_equals("FILETYPE");
      ++p;
    } else if (t.kind == Token::kWord && key == "VARIABLES") {
      ++p;
      skip_equals("VARIABLES");
      vars.clear();
      while (p < tok.size() && (tok[p].kind == Token::kString ||
                                (tok[p].kind == Token::kWord && !is_keyword(tok[p])))) {
        vars.push_back(tok[p++].text);
      }
    } else if (t.kind == Token::kWord && key == "ZONE") {
      const std::size_t zone_line = t.line;
      ++p;
      if (vars.empty()) fail(zone_line, "ZONE before VARIABLES");
      std::size_t ni = 1, nj = 1, nk = 1;
      std::string packing = "POINT";
      std::map<std::string, std::string> aux;
      // Zone header: KEY = VALUE pairs and AUXDATA name = "value" until data or a keyword.
      while (p < tok.size() && tok[p].kind == Token::kWord && !is_keyword(tok[p])) {
        double dummy;
        if (parse_number(tok[p].text, dummy)) break;
        const std::string k = upper(tok[p].text);
        const std::size_t kline = tok[p].line;
        ++p;
        if (k == "AUXDATA") {
          if (p >= tok.size() || tok[p].kind != Token::kWord) fail(kline, "expected AUXDATA name");
          const std::string name = tok[p++].text;
          skip_equals("AUXDATA " + name);
          if (p >= tok.size()) fail(kline, "missing value of AUXDATA " + name);
          aux[name] = tok[p++].text;
          continue;
        }
        skip_equals(k);
        if (p >= tok.size()) fail(kline, "missing value of " + k);
        const std::string value = tok[p++].text;
        auto count = [&](const std::string& v) {
          double d;
          if (!parse_number(v, d) || d < 1 || d != std::floor(d)) {
            fail(kline, k + " must be a positive integer, got \"" + v + "\"");
          }
          // A zone cannot have more nodes along an axis than the file has values
          // left; the bound also keeps the conversion below defined.
          if (d > static_cast<double>(tok.size() - p)) {
            fail(kline, k + " = " + v + " is more than the values in the rest of the file");
          }
          return static_cast<std::size_t>(d);
        };
        if (k == "I")
          ni = count(value);
        else if (k == "J")
          nj = count(value);
        else if (k == "K")
          nk = count(value);
        else if (k == "DATAPACKING" || k == "F")
          packing = upper(value);
        else if (k == "ZONETYPE" && upper(value) != "ORDERED") {
          fail(kline, "only ORDERED (structured) zones are supported, got ZONETYPE=" + value);
        } else if (k == "VARLOCATION" && upper(value).find("CELLCENTERED") != std::string::npos) {
          fail(kline, "cell-centred variables are not supported (nodal values only)");
        } else if (k == "N" || k == "E" || k == "NODES" || k == "ELEMENTS") {
          fail(kline, "finite-element zones are not supported (ORDERED zones only)");
        }
      }
      if (packing == "FEPOINT" || packing == "FEBLOCK")
        fail(zone_line, "finite-element zones are not supported");
      if (packing != "POINT" && packing != "BLOCK") {
        fail(zone_line, "DATAPACKING must be POINT or BLOCK, got " + packing);
      }
      if (!aux.count("spot") || !aux.count("direction_deg")) {
        fail(zone_line, "zone needs AUXDATA spot=\"…\" and AUXDATA direction_deg=\"…\"");
      }
      double spot = 0.0, dir = 0.0;
      if (!parse_number(aux["spot"], spot) || !is_spot_number(spot)) {
        fail(zone_line, "AUXDATA spot must be an integer >= 1, got \"" + aux["spot"] + "\"");
      }
      if (!parse_number(aux["direction_deg"], dir)) {
        fail(zone_line,
             "AUXDATA direction_deg must be a number, got \"" + aux["direction_deg"] + "\"");
      }
      // Column of each known variable.
      auto find = [&](const std::string& n) -> int {
        for (std::size_t v = 0; v < vars.size(); ++v) {
          if (upper(vars[v]) == upper(n)) return static_cast<int>(v);
        }
        return -1;
      };
      const int cx = find("x_m"), cy = find("y_m"), cz = find("z_m");
      int cval[6];
      for (int c = 0; c < 6; ++c) cval[c] = find(kValueColumns[c]);
      if (cx < 0 || cy < 0 || cval[0] < 0 || cval[1] < 0 || cval[2] < 0) {
        fail(zone_line, "VARIABLES must include x_m, y_m, u_over_V, v_over_V, w_over_V");
      }
      const int n_int = (cval[3] >= 0) + (cval[4] >= 0) + (cval[5] >= 0);
      if (n_int != 0 && n_int != 3) fail(zone_line, "give all three intensity variables or none");
      three_d = cz >= 0;
      intensities = n_int == 3;
      const std::size_t nv = vars.size(), left = tok.size() - p;
      // Each count is at most `left`, so neither product overflows before it is
      // compared; memory grows with the values actually read, never with the
      // counts alone.
      if (ni * nj > left || ni * nj * nk > left) {
        fail(zone_line, "zone needs " + std::to_string(ni) + " x " + std::to_string(nj) + " x " +
                            std::to_string(nk) + " nodes, more than the " + std::to_string(left) +
                            " values left in the file");
      }
      const std::size_t nodes = ni * nj * nk;
      std::vector<double> values(std::min(nodes * nv, left));
      std::vector<std::size_t> lines(values.size());
      // values[n] is reached only while a token is left, so n < left.
      for (std::size_t n = 0; n < nodes * nv; ++n) {
        if (p >= tok.size() || tok[p].kind != Token::kWord ||
            !parse_number(tok[p].text, values[n])) {
          fail(p < tok.size() ? tok[p].line : tok.back().line,
               "zone needs " + std::to_string(nodes * nv) + " values (" + std::to_string(nodes) +
                   " nodes x " + std::to_string(nv) + " variables), got " + std::to_string(n) +
                   (p < tok.size() ? " before \"" + tok[p].text + "\"" : " before the end"));
        }
        lines[n] = tok[p].line;
        ++p;
      }
      for (std::size_t n = 0; n < nodes; ++n) {
        // POINT: node-major; BLOCK: variable-major (each variable for all nodes).
        auto at = [&](int var) {
          const std::size_t idx = packing == "POINT" ? n * nv + static_cast<std::size_t>(var)
                                                     : static_cast<std::size_t>(var) * nodes + n;
          return idx;
        };
        AirwakeRecord r;
        r.spot = static_cast<int>(spot);
        r.direction_deg = dir;
        r.x = values[at(cx)];
        r.y = values[at(cy)];
        r.z = three_d ? values[at(cz)] : 0.0;
        for (int c = 0; c < (intensities ? 6 : 3); ++c) r.values[c] = values[at(cval[c])];
        r.line = lines[at(cx)];
        records.push_back(r);
      }
    } else {
      fail(t.line, "unexpected \"" + t.text + "\" (expected TITLE, VARIABLES or ZONE)");
    }
  }
  if (records.empty()) fail(0, "no ZONE with data");
  return build_data_set(records, label, three_d, intensities, comments);
}

AirwakeDataSet read_airwake_tecplot(const std::filesystem::path& file) {
  const InputFile in = read_input_file(file);
  AirwakeDataSet data = parse_airwake_tecplot(in.bytes, file.string());
  data.source = in.source;
  return data;
}

AirwakeDataSet read_airwake_file(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".csv") return read_airwake_csv(file);
  if (ext == ".dat" || ext == ".tec" || ext == ".plt" || ext == ".txt") {
    return read_airwake_tecplot(file);
  }
  throw InputError(file.string(), "",
                   "unknown airwake file type \"" + ext +
                       "\" (expected .csv, or Tecplot ASCII .dat/.tec/.plt/.txt)");
}

void check_airwake_file(const std::filesystem::path& file, std::vector<InputIssue>& issues) {
  try {
    (void)read_airwake_file(file);
  } catch (const InputError& e) {
    issues.insert(issues.end(), e.issues().begin(), e.issues().end());
  }
}

}  // namespace bladesail::environment
