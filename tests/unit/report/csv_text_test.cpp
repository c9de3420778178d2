// Text CSV as csv_field() writes it reads back field for field.
#include <gtest/gtest.h>

#include "report/csv_text.hpp"

namespace bladesail::report {
namespace {

TEST(CsvText, QuotedFieldsKeepCommasQuotesAndNewLines) {
  const TextTable t = parse_csv_text("# a comment\na,b,c\n1,\"x, \"\"y\"\"\nz\",3\r\n\n4,,\n5\n");
  ASSERT_EQ(t.columns, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"1", "x, \"y\"\nz", "3"}));
  EXPECT_EQ(t.rows[1], (std::vector<std::string>{"4", "", ""}));
  EXPECT_EQ(t.rows[2], (std::vector<std::string>{"5", "", ""}));  // padded to the header
  EXPECT_EQ(t.column("c"), 2u);
  EXPECT_EQ(t.column("missing"), 3u);
}

}  // namespace
}  // namespace bladesail::report
