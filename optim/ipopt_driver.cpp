// Placeholder while the ipopt driver is written (replaced in this session).
#include <stdexcept>

#include "optim/driver.hpp"

namespace bladesail::optim {
DriverResult run_ipopt(const DriverProblem&, const DriverOptions&) {
  throw std::logic_error("run_ipopt: not built yet");
}
}  // namespace bladesail::optim
