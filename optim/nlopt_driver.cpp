// Placeholder while the nlopt driver is written (replaced in this session).
#include <stdexcept>

#include "optim/driver.hpp"

namespace bladesail::optim {
DriverResult run_nlopt(const DriverProblem&, const DriverOptions&) {
  throw std::logic_error("run_nlopt: not built yet");
}
}  // namespace bladesail::optim
