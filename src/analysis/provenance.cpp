#include "analysis/provenance.hpp"

#include <ctime>

#include "core/version.hpp"

namespace bladesail::analysis {

std::string iso8601_utc(std::chrono::system_clock::time_point when) {
  const std::time_t t = std::chrono::system_clock::to_time_t(when);
  std::tm utc{};
  gmtime_r(&t, &utc);  // thread-safe, unlike gmtime
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

nlohmann::json provenance_json(const Provenance& p) {
  nlohmann::json inputs = nlohmann::json::array();
  for (const SourceFile& s : p.inputs) inputs.push_back({{"path", s.path}, {"xxh3_128", s.hash}});
  return {{"program", "bladesail"},
          {"version", program_version()},
          {"date_utc", p.date_utc},
          {"inputs", inputs},
          {"completed", p.completed}};
}

}  // namespace bladesail::analysis
