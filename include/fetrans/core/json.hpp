#pragma once
/// @file json.hpp
/// Matrices and required fields in JSON, for every model and pipeline file. A matrix is
/// {"rows": r, "cols": c, "data": [row-major values]}; doubles are written so that they read
/// back exactly, so save → load → save gives the same bytes.

#include <nlohmann/json.hpp>

#include <string>

#include "fetrans/core/types.hpp"

namespace fetrans {

/// The matrix as JSON. Throws NumericalError naming `what` and the element if one is not finite.
nlohmann::ordered_json matrix_to_json(const Eigen::Ref<const MatrixXd>& M, const std::string& what);
/// The inverse of matrix_to_json; throws InvalidArgument naming `what` for a malformed value.
MatrixXd matrix_from_json(const nlohmann::json& j, const std::string& what);
/// A matrix of exactly rows × cols, else ShapeError naming `what` and both shapes.
MatrixXd matrix_from_json(const nlohmann::json& j, const std::string& what, Index rows, Index cols);

/// j[key] as a non-negative integer (a count or a dimension); InvalidArgument otherwise.
Index count_field(const nlohmann::json& j, const char* key, const std::string& owner);

/// j[key], or InvalidArgument "<owner>: missing field '<key>'".
const nlohmann::json& required_field(const nlohmann::json& j, const char* key,
                                     const std::string& owner);

}  // namespace fetrans
