#include "detail.hpp"

#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/params.hpp"

namespace fetrans::preprocess_detail {

VectorXd vector_from_json(const nlohmann::json& j, const std::string& what) {
  const MatrixXd M = matrix_from_json(j, what);
  if (M.cols() != 1) throw InvalidArgument(what + ": expected one column, got " +
                                           std::to_string(M.cols()));
  return M.col(0);
}

RowVectorXd row_vector_from_json(const nlohmann::json& j, const std::string& what) {
  const MatrixXd M = matrix_from_json(j, what);
  if (M.rows() != 1)
    throw InvalidArgument(what + ": expected one row, got " + std::to_string(M.rows()));
  return M.row(0);
}

std::string format_number(double value) {
  // Whole numbers as integers ("100", not "1e+02"), others in the shortest exact form.
  if (std::isfinite(value) && value == std::round(value) && std::abs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  return detail::format_real(value);
}

}  // namespace fetrans::preprocess_detail
