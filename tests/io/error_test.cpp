#include "footnav/io/error.hpp"

#include <gtest/gtest.h>

namespace footnav::io {
namespace {

TEST(IoError, ToStringOmitsZeroLineAndColumn) {
  EXPECT_EQ((IoError{"a.csv", 3, 7, "bad"}).to_string(), "a.csv:3:7: bad");
  EXPECT_EQ((IoError{"a.csv", 3, 0, "bad"}).to_string(), "a.csv:3: bad");
  EXPECT_EQ((IoError{"a.csv", 0, 0, "bad"}).to_string(), "a.csv: bad");
  EXPECT_EQ((IoError{"", 0, 0, "bad"}).to_string(), "bad");
}

TEST(Result, HoldsValueOrError) {
  Result<int> good = 5;
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 5);
  Result<int> bad = IoError{"f", 1, 2, "m"};
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().line, 1u);
  Status s;
  EXPECT_TRUE(s.ok());
  Status e = IoError{"f", 0, 0, "m"};
  EXPECT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, "m");
}

}  // namespace
}  // namespace footnav::io
