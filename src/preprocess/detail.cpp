#include "detail.hpp"

#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/params.hpp"

namespace fetrans::preprocess_detail {

nlohmann::ordered_json matrix_to_json(const Eigen::Ref<const MatrixXd>& M) {
  nlohmann::ordered_json j;
  j["rows"] = M.rows();
  j["cols"] = M.cols();
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(M.size()));
  for (Index r = 0; r < M.rows(); ++r)
    for (Index c = 0; c < M.cols(); ++c) {
      if (!std::isfinite(M(r, c)))
        throw NumericalError("matrix_to_json: non-finite value at (" + std::to_string(r) + ", " +
                             std::to_string(c) + ")");
      values.push_back(M(r, c));
    }
  j["data"] = std::move(values);
  return j;
}

const nlohmann::json& required(const nlohmann::json& j, const char* key, const std::string& owner) {
  if (!j.is_object() || !j.contains(key))
    throw InvalidArgument(owner + ": missing field '" + key + "'");
  return j.at(key);
}

MatrixXd matrix_from_json(const nlohmann::json& j, const std::string& what) {
  const auto& rows = required(j, "rows", what);
  const auto& cols = required(j, "cols", what);
  const auto& data = required(j, "data", what);
  if (!rows.is_number_integer() || !cols.is_number_integer() || rows.get<Index>() < 0 ||
      cols.get<Index>() < 0 || !data.is_array())
    throw InvalidArgument(what + ": expected {rows, cols, data[]} with non-negative sizes");
  const Index r = rows.get<Index>(), c = cols.get<Index>();
  if (static_cast<Index>(data.size()) != r * c)
    throw InvalidArgument(what + ": " + std::to_string(data.size()) + " values for a " +
                          std::to_string(r) + " x " + std::to_string(c) + " matrix");
  MatrixXd M(r, c);
  std::size_t k = 0;
  for (Index i = 0; i < r; ++i)
    for (Index jj = 0; jj < c; ++jj, ++k) {
      if (!data[k].is_number())
        throw InvalidArgument(what + ": value " + std::to_string(k) + " is not a number");
      M(i, jj) = data[k].get<double>();
    }
  return M;
}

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
