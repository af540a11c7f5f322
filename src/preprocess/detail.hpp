#pragma once
// Helpers shared by the preprocessing sources (not installed): take names for messages and
// matrices in JSON.

#include <nlohmann/json.hpp>

#include <string>

#include "fetrans/core/json.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans::preprocess_detail {

/// "take 'path'" (or "an unnamed take") for error messages.
inline std::string take_name(const MotionClip& clip) {
  return clip.source.empty() ? std::string("an unnamed take") : "take '" + clip.source + "'";
}

/// The matrix in core/json.hpp's form; a non-finite value is a NumericalError.
inline nlohmann::ordered_json matrix_to_json(const Eigen::Ref<const MatrixXd>& M) {
  return ::fetrans::matrix_to_json(M, "preprocessing state");
}
using ::fetrans::matrix_from_json;
VectorXd vector_from_json(const nlohmann::json& j, const std::string& what);
RowVectorXd row_vector_from_json(const nlohmann::json& j, const std::string& what);

/// j[key], or an InvalidArgument naming `owner` and the key when absent.
inline const nlohmann::json& required(const nlohmann::json& j, const char* key,
                                      const std::string& owner) {
  return required_field(j, key, owner);
}

/// A number for messages: whole numbers as integers ("100"), others in the shortest text that
/// reads back as the same double ("0.1").
std::string format_number(double value);
}  // namespace fetrans::preprocess_detail
