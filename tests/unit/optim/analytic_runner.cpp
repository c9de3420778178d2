#include "analytic_runner.hpp"

#include <filesystem>
#include <memory>

namespace bladesail::optim::testing {

using nlohmann::json;

CaseRunner analytic_runner(AnalyticFunction down, AnalyticFunction up, std::atomic<long>* runs) {
  return [down, up, runs](const json& /*rotor*/, const json& c) {
    const AnalyticPoint p{
        c["wind"]["speed_kt"].get<double>() / 10.0, c["wind"]["direction_deg"].get<double>() / 10.0,
        c["initial_azimuth_deg"].get<double>(), c["solver"]["azimuth_step_deg"].get<double>()};
    PreparedCase prepared;
    prepared.dependencies = json::object();
    prepared.run = [down, up, runs, p] {
      if (runs != nullptr) ++*runs;
      CaseRun r;
      const std::optional<double> d = down(p);
      const std::optional<double> u = up ? up(p) : std::optional<double>(0.0);
      if (!d || !u) {
        r.ok = false;
        r.failure = "analytic run made to fail";
        r.metrics = {{"status", "failed"}};
        return r;
      }
      r.metrics = {{"status", "completed"}, {"max_down_tip_pct_R", *d}, {"max_up_tip_pct_R", *u}};
      return r;
    };
    return prepared;
  };
}

json analytic_study(const json& driver, const std::string& aggregate, const json& cases) {
  const std::filesystem::path root = BLADESAIL_SOURCE_DIR;
  auto variable = [](const char* name, const char* pointer) {
    return json{
        {"name", name},
        {"targets", json::array({{{"document", "case"}, {"pointer", pointer}, {"factor", 10.0}}})},
        {"lower", 0.0},
        {"upper", 4.0}};
  };
  json s{{"kind", "study"},
         {"name", "analytic"},
         {"case", (root / "studies/examples/h46_engage_linear.json").string()},
         {"design_variables",
          json::array({variable("u", "/wind/speed_kt"), variable("v", "/wind/direction_deg")})},
         {"objective", {{"metric", "max_down_tip_pct_R"}, {"aggregate", aggregate}}},
         {"driver", driver}};
  if (!cases.is_null()) s["cases"] = cases;
  return s;
}

}  // namespace bladesail::optim::testing
