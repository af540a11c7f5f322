#include "fetrans/core/json.hpp"

#include <cmath>
#include <vector>

#include "fetrans/core/errors.hpp"

namespace fetrans {

nlohmann::ordered_json matrix_to_json(const Eigen::Ref<const MatrixXd>& M, const std::string& what) {
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(M.size()));
  for (Index r = 0; r < M.rows(); ++r)
    for (Index c = 0; c < M.cols(); ++c) {
      if (!std::isfinite(M(r, c)))
        throw NumericalError(what + ": non-finite value at (" + std::to_string(r) + ", " +
                             std::to_string(c) + ")");
      values.push_back(M(r, c));
    }
  nlohmann::ordered_json j;
  j["rows"] = M.rows();
  j["cols"] = M.cols();
  j["data"] = std::move(values);
  return j;
}

const nlohmann::json& required_field(const nlohmann::json& j, const char* key,
                                     const std::string& owner) {
  if (!j.is_object() || !j.contains(key))
    throw InvalidArgument(owner + ": missing field '" + key + "'");
  return j.at(key);
}

Index count_field(const nlohmann::json& j, const char* key, const std::string& owner) {
  const auto& v = required_field(j, key, owner);
  if (!v.is_number_integer() || v.get<Index>() < 0)
    throw InvalidArgument(owner + ": '" + key + "' must be a non-negative integer, got " + v.dump());
  return v.get<Index>();
}

MatrixXd matrix_from_json(const nlohmann::json& j, const std::string& what) {
  const auto& rows = required_field(j, "rows", what);
  const auto& cols = required_field(j, "cols", what);
  const auto& data = required_field(j, "data", what);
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
      if (!data[k].is_number() || !std::isfinite(data[k].get<double>()))
        throw InvalidArgument(what + ": value " + std::to_string(k) + " is not a finite number");
      M(i, jj) = data[k].get<double>();
    }
  return M;
}

MatrixXd matrix_from_json(const nlohmann::json& j, const std::string& what, Index rows,
                          Index cols) {
  MatrixXd M = matrix_from_json(j, what);
  if (M.rows() != rows || M.cols() != cols)
    throw ShapeError(what + ": expected a " + std::to_string(rows) + " x " +
                     std::to_string(cols) + " matrix, got " + std::to_string(M.rows()) + " x " +
                     std::to_string(M.cols()));
  return M;
}

}  // namespace fetrans
