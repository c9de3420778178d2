// libFuzzer harness: core/csv_table (CsvTable::parse). Checks that a parsed
// table is consistent: every column has one value per row and every row a line.
#include <cstdlib>

#include "core/csv_table.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace bladesail;
  fuzz::expect_input_error_or_success([&] {
    const CsvTable t = CsvTable::parse(fuzz::text_of(data, size), "fuzz.csv");
    if (t.rows() == 0 || t.columns().empty() || t.row_lines().size() != t.rows()) std::abort();
    for (const auto& c : t.columns()) {
      if (t.column(c).size() != t.rows()) std::abort();
    }
  });
  return 0;
}
