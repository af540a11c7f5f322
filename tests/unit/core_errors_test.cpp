#include "fetrans/core/errors.hpp"

#include <gtest/gtest.h>

namespace fetrans {
namespace {

TEST(Errors, ParseErrorNamesFileAndLine) {
  const ParseError e("take.trc", ParseError::Line{7}, "expected 5 header lines");
  EXPECT_STREQ(e.what(), "take.trc:7: expected 5 header lines");
  EXPECT_EQ(e.file(), "take.trc");
  ASSERT_TRUE(e.line().has_value());
  EXPECT_EQ(*e.line(), 7);
  EXPECT_FALSE(e.byte_offset().has_value());
  EXPECT_EQ(e.detail(), "expected 5 header lines");
}

TEST(Errors, ParseErrorNamesFileAndByteOffset) {
  const ParseError e("take.c3d", ParseError::ByteOffset{513}, "expected 0x50 in the header");
  EXPECT_STREQ(e.what(), "take.c3d: byte 513: expected 0x50 in the header");
  ASSERT_TRUE(e.byte_offset().has_value());
  EXPECT_EQ(*e.byte_offset(), 513);
  EXPECT_FALSE(e.line().has_value());
}

TEST(Errors, NumericalErrorNamesEpochAndQuantity) {
  const NumericalError e(12, "W", "became non-finite");
  EXPECT_STREQ(e.what(), "epoch 12: W: became non-finite");
  EXPECT_EQ(e.epoch().value(), 12);
  EXPECT_EQ(e.quantity(), "W");
}

TEST(Errors, HierarchyAndExitCodes) {
  EXPECT_EQ(exit_code(InvalidArgument("x")), 2);
  EXPECT_EQ(exit_code(ShapeError("x")), 2);  // a ShapeError is an InvalidArgument
  EXPECT_EQ(exit_code(NumericalError("x")), 3);
  EXPECT_EQ(exit_code(ParseError("f", "x")), 1);
  EXPECT_EQ(exit_code(IoError("f", "x")), 1);
  EXPECT_EQ(exit_code(std::runtime_error("x")), 1);
  EXPECT_THROW(throw ShapeError("x"), InvalidArgument);
  EXPECT_THROW(throw IoError("f", "x"), Error);
  const IoError io("/no/such/file", "cannot open: No such file or directory");
  EXPECT_STREQ(io.what(), "/no/such/file: cannot open: No such file or directory");
  EXPECT_EQ(io.path(), "/no/such/file");
}

}  // namespace
}  // namespace fetrans
