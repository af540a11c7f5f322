#pragma once
/// @file types.hpp
/// Scalar and matrix aliases. One row per frame everywhere, column-major storage except where a
/// hot loop reads whole frames (RowMajorMatrix).

#include <Eigen/Dense>
#include <cstdint>

namespace fetrans {

using Index = Eigen::Index;

template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
/// A frame's values side by side in memory: for code that reads or writes whole frames at a time.
template <class Scalar>
using RowMajorMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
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
