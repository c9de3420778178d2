// libFuzzer harness: a rotor-speed profile table (operation::parse_profile_csv
// and check_profile_text). The two must agree: the checks pass exactly when
// the reader accepts; an accepted profile evaluates to finite values.
#include <cmath>
#include <cstdlib>
#include <vector>

#include "fuzz_support.hpp"
#include "operation/operation_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bladesail;
  const std::string text = fuzz::text_of(data, size);
  std::vector<InputIssue> issues;
  operation::check_profile_text(text, "p.csv", issues);
  bool accepted = false;
  fuzz::expect_input_error_or_success([&] {
    const operation::RotorSpeedProfile p = operation::parse_profile_csv(text, "p.csv");
    accepted = true;
    const double end = p.end_s();
    for (int k = -1; k <= 11; ++k) {
      const double t = end * k / 10.0;
      const operation::RotorSpeedSample s = p.at(t, 27.0);
      if (!std::isfinite(s.omega_rad_per_s) || !std::isfinite(s.azimuth_rad)) std::abort();
    }
  });
  if (accepted != issues.empty()) std::abort();
  return 0;
}
