#pragma once
/// @file types.hpp
/// Scalar and matrix aliases. One row per frame everywhere, column-major storage.

#include <Eigen/Dense>
#include <cstdint>

namespace fetrans {

using Index = Eigen::Index;

template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar>
using RowVector = Eigen::Matrix<Scalar, 1, Eigen::Dynamic>;

using MatrixXd = Matrix<double>;
using MatrixXf = Matrix<float>;
using VectorXd = Vector<double>;
using VectorXf = Vector<float>;
using RowVectorXd = RowVector<double>;

}  // namespace fetrans
