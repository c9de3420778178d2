// libFuzzer harness: an airfoil table (aero::AirfoilTable::parse_csv), then
// look-ups over the whole circle: a table that was accepted must answer
// finite coefficients at every angle (when its values are of a sane size:
// differences of values near the double range overflow, as they would anywhere).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "aero/airfoil.hpp"
#include "core/csv_table.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bladesail;
  fuzz::expect_input_error_or_success([&] {
    const std::string text = fuzz::text_of(data, size);
    const aero::AirfoilTable t = aero::AirfoilTable::parse_csv(text, "a.csv");
    const CsvTable raw = CsvTable::parse(text, "a.csv");
    double largest = 0.0;
    for (const char* c : {"cl", "cd", "cm"}) {
      for (double v : raw.column(c)) largest = std::max(largest, std::abs(v));
    }
    for (double a = -7.0; a <= 7.0; a += 0.37) {
      const aero::Coefficients c = t.at(a);
      const bool finite = std::isfinite(c.cl) && std::isfinite(c.cd) && std::isfinite(c.cm);
      if (!finite && largest < 1e100) std::abort();
    }
    (void)t.min_cd();
  });
  return 0;
}
