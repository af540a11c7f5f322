#include "fetrans/synth/capture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fetrans/synth/face.hpp"

namespace fetrans::synth {

namespace {

// A Poisson count by inversion (small means only).
Index poisson(double mean, RandomStream& rng) {
  Index k = 0;
  double p = std::exp(-mean), cumulative = p;
  const double u = rng.uniform();
  while (u > cumulative && k < 1000) {
    ++k;
    p *= mean / static_cast<double>(k);
    cumulative += p;
  }
  return k;
}

}  // namespace

MatrixXd marker_noise(Index frames, Index cols, double noise_mm, RandomStream& rng) {
  // Box-Muller on whole arrays (vectorised log, sin and cos): the cells in column-major order
  // take the cosine and sine halves of consecutive pairs.
  const Index cells = frames * cols, pairs = (cells + 1) / 2;
  Eigen::ArrayXd u1(pairs), u2(pairs);
  for (Index i = 0; i < pairs; ++i) {
    u1[i] = rng.uniform();
    u2[i] = rng.uniform();
  }
  const Eigen::ArrayXd radius = noise_mm * (-2.0 * u1.log()).sqrt();
  // single precision is plenty for the angle, and Eigen vectorises float sin and cos
  const Eigen::ArrayXf angle = (6.283185307179586476925 * u2).cast<float>();
  const Eigen::ArrayXf cos = angle.cos(), sin = angle.sin();
  Eigen::ArrayXd all(2 * pairs);
  all.head(pairs) = radius * cos.cast<double>();
  all.tail(pairs) = radius * sin.cast<double>();
  return Eigen::Map<const MatrixXd>(all.data(), frames, cols);
}

Index add_gaps(MatrixXd& data, int dims, double fps, double gap_rate, RandomStream& rng) {
  const auto& info = marker_set();
  const Index frames = data.rows();
  const double seconds = static_cast<double>(frames) / fps;
  const Index markers = data.cols() / dims;
  Index made = 0;
  for (Index m = 0; m < markers && m < static_cast<Index>(info.size()); ++m) {
    double factor = 1.0;
    if (info[m].inner_lip) factor = 6.0;
    else if (info[m].lip != LipSide::None || info[m].group == "eyelids") factor = 2.0;
    const Index events = poisson(gap_rate * factor * seconds, rng);
    for (Index e = 0; e < events; ++e) {
      const Index length = 2 + static_cast<Index>(rng.below(14));
      const Index start = static_cast<Index>(rng.below(static_cast<std::uint64_t>(std::max<Index>(frames, 1))));
      const Index stop = std::min(frames, start + length);
      for (Index f = start; f < stop; ++f) {
        if (!std::isnan(data(f, m * dims))) ++made;
        data.block(f, m * dims, 1, dims).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    }
  }
  return made;
}

Index add_swaps(MatrixXd& data, int dims, double fps, RandomStream& rng) {
  const auto names = marker_names();
  auto find = [&](const char* name) {
    return static_cast<Index>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const std::pair<const char*, const char*> pairs[] = {
      {"UIN_C", "LIN_C"}, {"UIN_1_L", "LIN_1_L"}, {"UIN_1_R", "LIN_1_R"},
      {"UIN_C", "UIN_1_L"}, {"LIN_C", "LIN_1_R"}};
  const Index frames = data.rows();
  const Index events = poisson(0.1 * static_cast<double>(frames) / fps, rng);
  for (Index e = 0; e < events; ++e) {
    const auto& pr = pairs[rng.below(5)];
    const Index a = find(pr.first), b = find(pr.second);
    const Index length = 5 + static_cast<Index>(rng.below(26));
    const Index start = static_cast<Index>(rng.below(static_cast<std::uint64_t>(std::max<Index>(frames, 1))));
    const Index n = std::min(frames - start, length);
    if (n <= 0 || (a + 1) * dims > data.cols() || (b + 1) * dims > data.cols()) continue;
    data.block(start, a * dims, n, dims).swap(data.block(start, b * dims, n, dims));
  }
  return events;
}

}  // namespace fetrans::synth
