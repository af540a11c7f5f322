#include "fetrans/baselines/trivial.hpp"

#include "fetrans/core/errors.hpp"
#include "fetrans/core/json.hpp"

namespace fetrans {

void ZeroVelocityModel::fit(const SequenceSet<double>& train) {
  input_dims_ = train.input_dims();
  output_dims_ = train.output_dims();
}

MatrixXd ZeroVelocityModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                             const Eigen::Ref<const MatrixXd>& initial_output,
                                             std::uint64_t) const {
  require_fitted(output_dims_ >= 0);
  check_predict_arguments(input, initial_output, input_dims_, output_dims_);
  const Index k = initial_output.rows();
  MatrixXd output(input.rows(), output_dims_);
  output.topRows(k) = initial_output;
  output.bottomRows(input.rows() - k).rowwise() = initial_output.row(k - 1);
  return output;
}

nlohmann::ordered_json ZeroVelocityModel::to_json() const {
  require_fitted(output_dims_ >= 0);
  return {{"kind", kind()}, {"input_dims", input_dims_}, {"output_dims", output_dims_}};
}

ZeroVelocityModel ZeroVelocityModel::from_json(const nlohmann::json& j) {
  ZeroVelocityModel model;
  model.input_dims_ = count_field(j, "input_dims", "ZeroVelocityModel::from_json");
  model.output_dims_ = count_field(j, "output_dims", "ZeroVelocityModel::from_json");
  return model;
}

CopyInputModel::CopyInputModel(MatrixXd linear, RowVectorXd offset)
    : linear_(std::move(linear)), offset_(std::move(offset)) {
  if (offset_.size() != linear_.cols())
    throw ShapeError("CopyInputModel: the map is " + std::to_string(linear_.rows()) + " x " +
                     std::to_string(linear_.cols()) + " but its offset has " +
                     std::to_string(offset_.size()) + " values");
}

void CopyInputModel::fit(const SequenceSet<double>& train) {
  if (linear_.size() == 0) {
    if (train.input_dims() != train.output_dims())
      throw ShapeError("CopyInputModel::fit: the identity map needs as many input as output "
                       "dimensions (got " + std::to_string(train.input_dims()) + " and " +
                       std::to_string(train.output_dims()) + "); give the map through marker space");
    linear_ = MatrixXd::Identity(train.input_dims(), train.output_dims());
    offset_ = RowVectorXd::Zero(train.output_dims());
  } else if (linear_.rows() != train.input_dims() || linear_.cols() != train.output_dims()) {
    throw ShapeError("CopyInputModel::fit: the map is " + std::to_string(linear_.rows()) + " x " +
                     std::to_string(linear_.cols()) + " but the data has " +
                     std::to_string(train.input_dims()) + " input and " +
                     std::to_string(train.output_dims()) + " output dimensions");
  }
}

MatrixXd CopyInputModel::predict_sequence(const Eigen::Ref<const MatrixXd>& input,
                                          const Eigen::Ref<const MatrixXd>& initial_output,
                                          std::uint64_t) const {
  require_fitted(linear_.size() > 0);
  check_predict_arguments(input, initial_output, linear_.rows(), linear_.cols());
  const Index k = initial_output.rows();
  MatrixXd output(input.rows(), linear_.cols());
  output.topRows(k) = initial_output;
  output.bottomRows(input.rows() - k) = (input.bottomRows(input.rows() - k) * linear_).rowwise() + offset_;
  return output;
}

nlohmann::ordered_json CopyInputModel::to_json() const {
  require_fitted(linear_.size() > 0);
  nlohmann::ordered_json j;
  j["kind"] = kind();
  j["linear"] = matrix_to_json(linear_, "CopyInputModel linear");
  j["offset"] = matrix_to_json(offset_, "CopyInputModel offset");
  return j;
}

CopyInputModel CopyInputModel::from_json(const nlohmann::json& j) {
  const std::string owner = "CopyInputModel::from_json";
  MatrixXd linear = matrix_from_json(required_field(j, "linear", owner), owner + " linear");
  RowVectorXd offset = matrix_from_json(required_field(j, "offset", owner), owner + " offset", 1, linear.cols());
  return CopyInputModel(std::move(linear), std::move(offset));
}

}  // namespace fetrans
