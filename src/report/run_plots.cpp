// Placeholder until the run plots land (issue #16): no plots yet.
#include "report/run_plots.hpp"

namespace bladesail::report {

std::vector<Plot> write_run_plots(const std::filesystem::path&, const std::filesystem::path&,
                                  const std::string&, std::ostream&) {
  return {};
}

}  // namespace bladesail::report
