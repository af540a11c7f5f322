#include "fetrans/preprocess/resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "fetrans/core/errors.hpp"

namespace fetrans {

MatrixXd resample(const Eigen::Ref<const MatrixXd>& X, const Eigen::Ref<const VectorXd>& times,
                  Interpolation interpolation) {
  const Index n = X.rows();
  if (n == 0) throw ShapeError("resample: the input has no frames");
  MatrixXd out(times.size(), X.cols());
  const double last = static_cast<double>(n - 1);
  for (Index k = 0; k < times.size(); ++k) {
    const double t = times[k];
    if (!std::isfinite(t))
      throw InvalidArgument("resample: time " + std::to_string(k) + " is not finite");
    const double tc = std::clamp(t, 0.0, last);
    const Index i = std::min(static_cast<Index>(tc), std::max<Index>(n - 2, 0));
    const double u = tc - static_cast<double>(i);
    if (n == 1) {
      out.row(k) = X.row(0);
    } else if (interpolation == Interpolation::Linear || n == 2) {
      out.row(k) = (1.0 - u) * X.row(i) + u * X.row(i + 1);
    } else {
      // Catmull-Rom on p0..p3 with the end tangents taken one-sided (p0 = p1 or p3 = p2).
      const auto p1 = X.row(i), p2 = X.row(i + 1);
      const auto p0 = X.row(i > 0 ? i - 1 : i);
      const auto p3 = X.row(i + 2 < n ? i + 2 : i + 1);
      const double h0 = i > 0 ? 0.5 : 1.0, h1 = i + 2 < n ? 0.5 : 1.0;
      const double u2 = u * u, u3 = u2 * u;
      const double a = 2 * u3 - 3 * u2 + 1, b = u3 - 2 * u2 + u, c = -2 * u3 + 3 * u2,
                   d = u3 - u2;
      out.row(k) = a * p1 + c * p2 + (b * h0) * (p2 - p0) + (d * h1) * (p3 - p1);
    }
  }
  return out;
}

MotionClip resample(const MotionClip& clip, const Eigen::Ref<const VectorXd>& times, double fps,
                    Interpolation interpolation) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw InvalidArgument("resample: fps (" + std::to_string(fps) + ") must be positive");
  if (clip.frames() == 0)
    throw ShapeError("resample: take '" + clip.source + "' has no frames");
  MotionClip out;
  out.dims = clip.dims;
  out.fps = fps;
  out.marker_names = clip.marker_names;
  out.source = clip.source;
  out.data = resample(clip.data, times, interpolation);
  return out;
}

}  // namespace fetrans
