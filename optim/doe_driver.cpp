// Placeholder while the doe driver is written (replaced in this session).
#include <stdexcept>

#include "optim/driver.hpp"

namespace bladesail::optim {
DriverResult run_doe(const DriverProblem&, const DriverOptions&) {
  throw std::logic_error("run_doe: not built yet");
}
}  // namespace bladesail::optim
