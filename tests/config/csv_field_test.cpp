// RFC 4180 quoting of CSV fields: plain text unchanged, a field with a comma,
// quote, CR or LF quoted with its quotes doubled.
#include <gtest/gtest.h>

#include "lib/config/csv_field.hpp"

namespace sptune {
namespace {

TEST(CsvField, PlainTextAndNumbersAreUnchanged) {
  EXPECT_EQ(csv_field("kp"), "kp");
  EXPECT_EQ(csv_field("-1.5e-07"), "-1.5e-07");
  EXPECT_EQ(csv_field(""), "");
}

TEST(CsvField, SeparatorsAndQuotesAreQuoted) {
  EXPECT_EQ(csv_field("worst rms_error[x,y,z]"), "\"worst rms_error[x,y,z]\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("a\nb"), "\"a\nb\"");
  EXPECT_EQ(csv_field("a\rb"), "\"a\rb\"");
}

TEST(CsvField, LineJoinsQuotedFieldsAndEndsInNewline) {
  EXPECT_EQ(csv_line({"k", "worst rms_error[x,y,z]", "chosen"}), "k,\"worst rms_error[x,y,z]\",chosen\n");
  EXPECT_EQ(csv_line({}), "\n");
}

}  // namespace
}  // namespace sptune
