#include "fetrans/core/json.hpp"

#include <gtest/gtest.h>

#include "eigen_near.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {
namespace {

TEST(Json, MatrixRoundTripIsExactAndStable) {
  MatrixXd M(2, 3);
  M << 0.1, 1.0 / 3.0, -2e-300, 1e300, 0.0, 5.0;
  const auto j = matrix_to_json(M, "M");
  EXPECT_EQ(j["rows"], 2);
  EXPECT_EQ(j["cols"], 3);
  const MatrixXd back = matrix_from_json(nlohmann::json::parse(j.dump()), "M");
  EXPECT_EIGEN_NEAR(back, M, 0.0);  // exact: doubles are written to round-trip
  EXPECT_EQ(matrix_to_json(back, "M").dump(), j.dump());
  EXPECT_EQ(matrix_from_json(j, "M", 2, 3).cols(), 3);
}

TEST(Json, ErrorsNameTheField) {
  MatrixXd bad(1, 2);
  bad << 1.0, NAN;
  try {
    matrix_to_json(bad, "Iotrbm W");
    FAIL() << "no exception";
  } catch (const NumericalError& e) {
    EXPECT_STREQ(e.what(), "Iotrbm W: non-finite value at (0, 1)");
  }
  const auto j = nlohmann::json::parse(R"({"rows": 2, "cols": 2, "data": [1, 2, 3]})");
  try {
    matrix_from_json(j, "Pca components");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "Pca components: 3 values for a 2 x 2 matrix");
  }
  const auto ok = nlohmann::json::parse(R"({"rows": 1, "cols": 2, "data": [1, 2]})");
  try {
    matrix_from_json(ok, "W", 2, 1);
    FAIL() << "no exception";
  } catch (const ShapeError& e) {
    EXPECT_STREQ(e.what(), "W: expected a 2 x 1 matrix, got 1 x 2");
  }
  try {
    required_field(nlohmann::json::object(), "weights", "model file");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "model file: missing field 'weights'");
  }
  EXPECT_THROW(matrix_from_json(nlohmann::json::parse(R"({"rows": 1, "cols": 1, "data": ["x"]})"), "M"),
               InvalidArgument);
}

}  // namespace
}  // namespace fetrans
