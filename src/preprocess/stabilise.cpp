#include "fetrans/preprocess/stabilise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "detail.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"

namespace fetrans {

using preprocess_detail::take_name;

namespace {

template <int D>
using PointsD = Eigen::Matrix<double, D, Eigen::Dynamic>;  // one column per point

// Fits Q ≈ A·P + b on the first n columns. False when the layout is degenerate. Fixed-size
// algebra only, so a frame costs no allocation.
template <int D>
bool solve_frame(const PointsD<D>& P, const PointsD<D>& Q, Index n, StabiliseMethod method,
                 Eigen::Matrix<double, D, D>& A, Eigen::Matrix<double, D, 1>& b, double& s) {
  using Mat = Eigen::Matrix<double, D, D>;
  using Vec = Eigen::Matrix<double, D, 1>;
  const Vec mp = P.leftCols(n).rowwise().mean();
  const Vec mq = Q.leftCols(n).rowwise().mean();
  Mat Sqp = Mat::Zero(), Spp = Mat::Zero();
  for (Index k = 0; k < n; ++k) {
    const Vec p = P.col(k) - mp, q = Q.col(k) - mq;
    Sqp.noalias() += q * p.transpose();
    Spp.noalias() += p * p.transpose();
  }
  const double var_p = Spp.trace();
  if (!(var_p > 0)) return false;
  if (method == StabiliseMethod::Affine) {
    // Normal equations of the centred least-squares problem: A·Spp = Sqp. The points span
    // every axis when λmin(Spp) is not negligible; λmin ≥ det / traceᴰ⁻¹ bounds it cheaply.
    const double det = Spp.determinant();
    if (!(det > 1e-10 * std::pow(var_p, D))) return false;
    A = Sqp * Spp.inverse();
    s = std::pow(std::abs(A.determinant()), 1.0 / D);
  } else {
    // Umeyama (1991), eqs. (39)-(42): R = U S Vᵀ with S flipping the last axis when
    // det(U)·det(V) < 0, so that R is a rotation and never a reflection.
    // Square input: no QR preconditioning is needed (and skipping it halves the cost).
    Eigen::JacobiSVD<Mat, Eigen::NoQRPreconditioner> svd(Sqp,
                                                         Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vec sv = svd.singularValues();
    // The rotation is undetermined when the points are collinear (rank < D − 1).
    if (!(sv(D - 2) > 1e-12 * sv(0))) return false;
    Vec sign = Vec::Ones();
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) sign(D - 1) = -1.0;
    const Mat R = svd.matrixU() * sign.asDiagonal() * svd.matrixV().transpose();
    s = method == StabiliseMethod::Similarity ? sv.dot(sign) / var_p : 1.0;
    A = s * R;
  }
  b = mq - A * mp;
  return A.allFinite() && b.allFinite();
}

int min_points(int dims, StabiliseMethod method) {
  return dims == 3 && method == StabiliseMethod::Affine ? 4 : 3;
}

// "a rigid", "a similarity", "an affine": for messages.
std::string method_name(StabiliseMethod method) {
  switch (method) {
    case StabiliseMethod::Rigid: return "a rigid";
    case StabiliseMethod::Similarity: return "a similarity";
    case StabiliseMethod::Affine: return "an affine";
  }
  return "?";
}

template <int D>
PoseFit fit_pose_d(const Eigen::Ref<const MatrixXd>& source, const Eigen::Ref<const MatrixXd>& target,
                   StabiliseMethod method) {
  const PointsD<D> P = source.transpose(), Q = target.transpose();
  Eigen::Matrix<double, D, D> A;
  Eigen::Matrix<double, D, 1> b;
  double s = 1.0;
  if (!solve_frame<D>(P, Q, P.cols(), method, A, b, s))
    throw InvalidArgument("fit_pose: the " + std::to_string(P.cols()) +
                          " points are degenerate (collinear" +
                          std::string(D == 3 && method == StabiliseMethod::Affine
                                          ? " or coplanar" : "") +
                          ") for " + method_name(method) + " fit");
  return PoseFit{A, b, s};
}

// A_t as a fixed-size matrix (no allocation).
template <int D>
Eigen::Matrix<double, D, D, Eigen::RowMajor> linear_of(const HeadPose& pose, Index t) {
  const Eigen::Matrix<double, 1, D * D> row = pose.linear.row(t);
  return Eigen::Map<const Eigen::Matrix<double, D, D, Eigen::RowMajor>>(row.data());
}

// Linear interpolation of the poses of frames in (a, b) from frames a and b; rotations by
// slerp (3D) or by angle (2D), so that interpolated rigid poses stay rigid.
template <int D>
void interpolate_pose(HeadPose& pose, Index a, Index b, Index t) {
  const double u = static_cast<double>(t - a) / static_cast<double>(b - a);
  pose.translation.row(t) = (1 - u) * pose.translation.row(a) + u * pose.translation.row(b);
  pose.scale(t) = (1 - u) * pose.scale(a) + u * pose.scale(b);
  if (pose.method == StabiliseMethod::Affine) {
    pose.linear.row(t) = (1 - u) * pose.linear.row(a) + u * pose.linear.row(b);
    return;
  }
  using Mat = Eigen::Matrix<double, D, D, Eigen::RowMajor>;
  const Mat Ra = linear_of<D>(pose, a) / pose.scale(a);
  const Mat Rb = linear_of<D>(pose, b) / pose.scale(b);
  Mat R;
  if constexpr (D == 3) {
    const Eigen::Quaterniond qa{Eigen::Matrix3d(Ra)}, qb{Eigen::Matrix3d(Rb)};
    R = qa.slerp(u, qb).toRotationMatrix();
  } else {
    const double ta = std::atan2(Ra(1, 0), Ra(0, 0));
    const double delta = std::remainder(std::atan2(Rb(1, 0), Rb(0, 0)) - ta, 2 * M_PI);
    R = Eigen::Rotation2Dd(ta + u * delta).toRotationMatrix();
  }
  R *= pose.scale(t);
  pose.linear.row(t) = Eigen::Map<const Eigen::Matrix<double, 1, D * D>>(R.data());
}

constexpr Index kFrameBlock = 512;  // frames per parallel task

// out.col(m·D + r) = Σ_c M_t(r, c) · in.col(m·D + c) + v_t(r) for the frames t of block
// [t0, t0 + len); M is #frames × D² (row-major per frame), v #frames × D. The block's M and v
// stay in cache while every marker column is read and written once, vectorised over frames.
template <int D>
void map_block(const MatrixXd& in, const MatrixXd& M, const MatrixXd& v, MatrixXd& out, Index t0,
               Index len) {
  for (Index m = 0; m < in.cols() / D; ++m)
    for (int r = 0; r < D; ++r) {
      auto o = out.col(m * D + r).segment(t0, len).array();
      auto x = [&](int c) { return in.col(m * D + c).segment(t0, len).array(); };
      auto a = [&](int c) { return M.col(r * D + c).segment(t0, len).array(); };
      if constexpr (D == 3)
        o = v.col(r).segment(t0, len).array() + a(0) * x(0) + a(1) * x(1) + a(2) * x(2);
      else
        o = v.col(r).segment(t0, len).array() + a(0) * x(0) + a(1) * x(1);
    }
}

// Calls body(t0, len) for consecutive blocks of frames, in parallel (each block independent,
// so the result does not depend on the thread count).
template <class Body>
void for_frame_blocks(Index n, Body&& body) {
  const Index blocks = (n + kFrameBlock - 1) / kFrameBlock;
  parallel_for(0, blocks, 0, [&](Index b) {
    const Index t0 = b * kFrameBlock;
    body(t0, std::min(kFrameBlock, n - t0));
  });
}

std::vector<Index> marker_indices(const MotionClip& clip, const std::vector<std::string>& names,
                                  const char* who) {
  std::vector<Index> idx;
  idx.reserve(names.size());
  for (const auto& name : names) {
    const Index m = clip.find_marker(name);
    if (m < 0)
      throw InvalidArgument(std::string(who) + ": " + take_name(clip) + " has no marker '" +
                            name + "'");
    idx.push_back(m);
  }
  return idx;
}

bool frame_has(const MotionClip& clip, Index t, const std::vector<Index>& markers) {
  for (Index m : markers)
    if (clip.is_gap(t, m)) return false;
  return true;
}

template <int D>
StabiliseResult apply_d(const MotionClip& take, const MatrixXd& reference,
                        const std::vector<Index>& stable, const StabiliseParams& params) {
  using Mat = Eigen::Matrix<double, D, D>;
  using Vec = Eigen::Matrix<double, D, 1>;
  const Index n = take.frames(), S = static_cast<Index>(stable.size());
  const int need = min_points(D, params.method);
  StabiliseResult result;
  HeadPose& pose = result.pose;
  pose.dims = D;
  pose.method = params.method;
  pose.linear.resize(n, D * D);
  pose.translation.resize(n, D);
  pose.scale.resize(n);
  result.residual.setConstant(n, std::numeric_limits<double>::quiet_NaN());

  const PointsD<D> ref_all = reference.transpose();
  std::vector<char> fitted(static_cast<std::size_t>(n), 0);
  for_frame_blocks(n, [&](Index t0, Index len) {
    PointsD<D> P(D, S), Q(D, S);  // the valid stable markers of one frame
    Mat A;
    Vec b;
    double s = 1.0;
    for (Index t = t0; t < t0 + len; ++t) {
      Index count = 0;
      for (Index k = 0; k < S; ++k) {
        const Index col = stable[static_cast<std::size_t>(k)] * D;
        if (std::isnan(take.data(t, col))) continue;
        for (int a = 0; a < D; ++a) Q(a, count) = take.data(t, col + a);
        P.col(count) = ref_all.col(k);
        ++count;
      }
      if (count < need || !Q.leftCols(count).allFinite() ||
          !solve_frame<D>(P, Q, count, params.method, A, b, s))
        continue;
      fitted[static_cast<std::size_t>(t)] = 1;
      const Eigen::Matrix<double, D, D, Eigen::RowMajor> Ar = A;
      pose.linear.row(t) = Eigen::Map<const Eigen::Matrix<double, 1, D * D>>(Ar.data());
      pose.translation.row(t) = b.transpose();
      pose.scale(t) = s;
      double sq = 0;
      const Mat Ai = A.inverse();
      for (Index k = 0; k < count; ++k) sq += (Ai * (Q.col(k) - b) - P.col(k)).squaredNorm();
      result.residual(t) = std::sqrt(sq / static_cast<double>(count));
    }
  });

  // Frames without a fit: interpolated between fitted neighbours, held at the ends, or refused.
  Index previous = -1;
  for (Index t = 0; t <= n; ++t) {
    if (t < n && !fitted[static_cast<std::size_t>(t)]) continue;
    if (t > previous + 1) {
      const FrameRange range{previous + 1, t - 1};
      if (params.missing == MissingPose::Fail || (previous < 0 && t == n))
        throw InvalidArgument(
            "Stabiliser::apply: " + take_name(take) + ": frames " + std::to_string(range.first) +
            "-" + std::to_string(range.last) + " have fewer than " + std::to_string(need) +
            " valid stable markers in a usable layout" +
            (previous < 0 && t == n ? std::string(" (no frame can be fitted)") : std::string()));
      for (Index u = range.first; u <= range.last; ++u) {
        if (previous < 0 || t == n) {
          const Index from = previous < 0 ? t : previous;  // hold the nearest fitted pose
          pose.linear.row(u) = pose.linear.row(from);
          pose.translation.row(u) = pose.translation.row(from);
          pose.scale(u) = pose.scale(from);
        } else {
          interpolate_pose<D>(pose, previous, t, u);
        }
      }
      result.interpolated.push_back(range);
    }
    previous = t;
  }

  result.clip.dims = D;
  result.clip.fps = take.fps;
  result.clip.marker_names = take.marker_names;
  result.clip.source = take.source;
  result.clip.data.resize(n, take.data.cols());
  MatrixXd inverse(n, D * D), inverse_shift(n, D);
  for_frame_blocks(n, [&](Index t0, Index len) {
    using RowMat = Eigen::Matrix<double, D, D, Eigen::RowMajor>;
    for (Index t = t0; t < t0 + len; ++t) {
      const RowMat Ai = linear_of<D>(pose, t).inverse();
      inverse.row(t) = Eigen::Map<const Eigen::Matrix<double, 1, D * D>>(Ai.data());
      inverse_shift.row(t) = -(Ai * pose.translation.row(t).transpose()).transpose();
    }
    map_block<D>(take.data, inverse, inverse_shift, result.clip.data, t0, len);
  });
  return result;
}

}  // namespace

PoseFit fit_pose(const Eigen::Ref<const MatrixXd>& source, const Eigen::Ref<const MatrixXd>& target,
                 StabiliseMethod method) {
  if (source.rows() != target.rows() || source.cols() != target.cols())
    throw ShapeError("fit_pose: source is " + std::to_string(source.rows()) + " x " +
                     std::to_string(source.cols()) + " but target is " +
                     std::to_string(target.rows()) + " x " + std::to_string(target.cols()));
  if (source.cols() != 2 && source.cols() != 3)
    throw ShapeError("fit_pose: points must have 2 or 3 coordinates, not " +
                     std::to_string(source.cols()));
  const int need = min_points(static_cast<int>(source.cols()), method);
  if (source.rows() < need)
    throw InvalidArgument("fit_pose: " + method_name(method) + " fit needs at least " +
                          std::to_string(need) + " points, got " + std::to_string(source.rows()));
  if (!source.allFinite() || !target.allFinite())
    throw InvalidArgument("fit_pose: the points contain NaN or infinite values");
  return source.cols() == 2 ? fit_pose_d<2>(source, target, method)
                            : fit_pose_d<3>(source, target, method);
}

MatrixXd HeadPose::linear_at(Index t) const {
  MatrixXd A(dims, dims);
  for (int r = 0; r < dims; ++r)
    for (int c = 0; c < dims; ++c) A(r, c) = linear(t, r * dims + c);
  return A;
}

MatrixXd HeadPose::rotation_at(Index t) const { return linear_at(t) / scale(t); }

Stabiliser::Stabiliser(MarkerRoles roles, StabiliseParams params)
    : params_(params), roles_(std::move(roles)) {
  validate(params_);
  if (roles_.upper_lip.size() != roles_.lower_lip.size())
    throw InvalidArgument("Stabiliser: " + std::to_string(roles_.upper_lip.size()) +
                          " upper lip markers but " + std::to_string(roles_.lower_lip.size()) +
                          " lower lip markers (they are paired)");
  if (roles_.stable.size() < 3)
    throw InvalidArgument("Stabiliser: " + std::to_string(roles_.stable.size()) +
                          " stable markers given; at least 3 are needed");
}

void Stabiliser::fit(const MotionClip& neutral) {
  neutral.validate();
  if (neutral.frames() == 0)
    throw InvalidArgument("Stabiliser::fit: " + take_name(neutral) + " has no frames");
  const auto stable = marker_indices(neutral, roles_.stable, "Stabiliser::fit");
  const int need = min_points(neutral.dims, params_.method);
  if (static_cast<int>(stable.size()) < need)
    throw InvalidArgument("Stabiliser::fit: " + method_name(params_.method) + " fit in " +
                          std::to_string(neutral.dims) + "D needs at least " +
                          std::to_string(need) + " stable markers, " +
                          std::to_string(stable.size()) + " given");
  Index frame = params_.reference_frame;
  if (frame >= neutral.frames())
    throw InvalidArgument("Stabiliser::fit: reference_frame (" + std::to_string(frame) +
                          ") is past the last frame of " + take_name(neutral) + " (" +
                          std::to_string(neutral.frames()) + " frames)");
  if (frame < 0) {
    const auto upper = marker_indices(neutral, roles_.upper_lip, "Stabiliser::fit");
    const auto lower = marker_indices(neutral, roles_.lower_lip, "Stabiliser::fit");
    double best = std::numeric_limits<double>::infinity();
    for (Index t = 0; t < neutral.frames(); ++t) {
      if (!frame_has(neutral, t, stable) || !frame_has(neutral, t, upper) ||
          !frame_has(neutral, t, lower))
        continue;
      if (upper.empty()) {  // no lips named: the first complete frame
        frame = t;
        break;
      }
      double opening = 0;
      for (std::size_t k = 0; k < upper.size(); ++k)
        opening += (neutral.marker(upper[k]).row(t) - neutral.marker(lower[k]).row(t)).norm();
      if (opening < best) {
        best = opening;
        frame = t;
      }
    }
    if (frame < 0)
      throw InvalidArgument("Stabiliser::fit: no frame of " + take_name(neutral) +
                            " has every stable" + (upper.empty() ? "" : " and lip") +
                            " marker present");
  }
  for (std::size_t k = 0; k < stable.size(); ++k)
    if (neutral.is_gap(frame, stable[k]))
      throw InvalidArgument("Stabiliser::fit: stable marker '" + roles_.stable[k] +
                            "' is missing in the reference frame " + std::to_string(frame) +
                            " of " + take_name(neutral));
  dims_ = neutral.dims;
  reference_frame_ = frame;
  reference_.resize(static_cast<Index>(stable.size()), dims_);
  for (std::size_t k = 0; k < stable.size(); ++k)
    reference_.row(static_cast<Index>(k)) = neutral.marker(stable[k]).row(frame);
}

StabiliseResult Stabiliser::apply(const MotionClip& take) const {
  if (!fitted()) throw InvalidArgument("Stabiliser::apply: the stabiliser has not been fitted");
  take.validate();
  if (take.frames() == 0)
    throw InvalidArgument("Stabiliser::apply: " + take_name(take) + " has no frames");
  if (take.dims != dims_)
    throw ShapeError("Stabiliser::apply: " + take_name(take) + " has " +
                     std::to_string(take.dims) + "D markers but the reference is " +
                     std::to_string(dims_) + "D");
  const auto stable = marker_indices(take, roles_.stable, "Stabiliser::apply");
  return dims_ == 2 ? apply_d<2>(take, reference_, stable, params_)
                    : apply_d<3>(take, reference_, stable, params_);
}

nlohmann::ordered_json Stabiliser::to_json() const {
  nlohmann::ordered_json j;
  j["params"] = params_to_json(params_);
  j["stable"] = roles_.stable;
  j["upper_lip"] = roles_.upper_lip;
  j["lower_lip"] = roles_.lower_lip;
  j["dims"] = dims_;
  j["reference_frame"] = reference_frame_;
  j["reference"] = preprocess_detail::matrix_to_json(reference_);
  return j;
}

Stabiliser Stabiliser::from_json(const nlohmann::json& j) {
  using preprocess_detail::required;
  const std::string owner = "Stabiliser::from_json";
  StabiliseParams params;
  params_from_json(params, required(j, "params", owner));
  MarkerRoles roles;
  try {
    roles.stable = required(j, "stable", owner).get<std::vector<std::string>>();
    roles.upper_lip = required(j, "upper_lip", owner).get<std::vector<std::string>>();
    roles.lower_lip = required(j, "lower_lip", owner).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    throw InvalidArgument(owner + ": marker roles must be arrays of names");
  }
  Stabiliser s(std::move(roles), params);
  const auto& dims = required(j, "dims", owner);
  const auto& frame = required(j, "reference_frame", owner);
  if (!dims.is_number_integer() || (dims.get<int>() != 2 && dims.get<int>() != 3))
    throw InvalidArgument(owner + ": dims must be 2 or 3, got " + dims.dump());
  if (!frame.is_number_integer())
    throw InvalidArgument(owner + ": reference_frame must be an integer, got " + frame.dump());
  s.dims_ = dims.get<int>();
  s.reference_frame_ = frame.get<Index>();
  s.reference_ = preprocess_detail::matrix_from_json(required(j, "reference", owner),
                                                     owner + ": reference");
  if (s.reference_.rows() != static_cast<Index>(s.roles_.stable.size()) ||
      s.reference_.cols() != s.dims_)
    throw InvalidArgument(owner + ": reference is " + std::to_string(s.reference_.rows()) +
                          " x " + std::to_string(s.reference_.cols()) + ", expected " +
                          std::to_string(s.roles_.stable.size()) + " x " +
                          std::to_string(s.dims_));
  return s;
}

MotionClip apply_head_motion(const MotionClip& stabilised, const HeadPose& pose) {
  stabilised.validate();
  if (stabilised.frames() != pose.frames() || stabilised.dims != pose.dims)
    throw ShapeError("apply_head_motion: " + take_name(stabilised) + " has " +
                     std::to_string(stabilised.frames()) + " frames of " +
                     std::to_string(stabilised.dims) + "D markers but the head pose has " +
                     std::to_string(pose.frames()) + " frames of " + std::to_string(pose.dims) +
                     "D");
  MotionClip out = stabilised;
  for_frame_blocks(out.frames(), [&](Index t0, Index len) {
    if (pose.dims == 2)
      map_block<2>(stabilised.data, pose.linear, pose.translation, out.data, t0, len);
    else
      map_block<3>(stabilised.data, pose.linear, pose.translation, out.data, t0, len);
  });
  return out;
}

}  // namespace fetrans
