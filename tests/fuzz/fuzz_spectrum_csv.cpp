// libFuzzer harness: a turbulence spectrum table (environment::parse_spectrum_csv).
#include <cstdlib>
#include <vector>

#include "environment/environment_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bladesail;
  fuzz::expect_input_error_or_success([&] {
    std::vector<double> f, psd;
    environment::parse_spectrum_csv(fuzz::text_of(data, size), "s.csv", f, psd);
    if (f.size() < 2 || f.size() != psd.size()) std::abort();
  });
  return 0;
}
