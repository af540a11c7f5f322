#pragma once
// Smooth random signals and pulses shared by the generator's parts.

#include <cmath>

#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans::synth::detail {

inline constexpr double kPi = 3.14159265358979323846;

/// A smooth random signal of unit RMS: three sinusoids of random frequency in [f_lo, f_hi] Hz,
/// random phase and weight.
struct Wiggle {
  double freq[3], phase[3], weight[3];

  Wiggle(RandomStream& rng, double f_lo, double f_hi) {
    double total = 0;
    for (int k = 0; k < 3; ++k) {
      freq[k] = f_lo + (f_hi - f_lo) * rng.uniform();
      phase[k] = 2 * kPi * rng.uniform();
      weight[k] = 0.5 + rng.uniform();
      total += weight[k] * weight[k] / 2;
    }
    for (double& w : weight) w /= std::sqrt(total);
  }

  double operator()(double t) const {
    double v = 0;
    for (int k = 0; k < 3; ++k) v += weight[k] * std::sin(2 * kPi * freq[k] * t + phase[k]);
    return v;
  }

  /// The signal at frames 0 .. frames-1, vectorised (the sines in single precision: errors
  /// of about 1e-6 of the amplitude).
  VectorXd sample(Index frames, double fps) const {
    const Eigen::ArrayXd t = Eigen::ArrayXd::LinSpaced(frames, 0.0, static_cast<double>(frames - 1)) / fps;
    Eigen::ArrayXd v = Eigen::ArrayXd::Zero(frames);
    Eigen::ArrayXf arg(frames);
    for (int k = 0; k < 3; ++k) {
      arg = (2 * kPi * freq[k] * t + phase[k]).cast<float>();
      arg = arg.sin();
      v += weight[k] * arg.cast<double>();
    }
    return v.matrix();
  }
};

/// A raised-cosine pulse of unit height, `width` seconds wide, centred at `centre`.
inline double pulse(double t, double centre, double width) {
  const double x = (t - centre) / width;
  return std::abs(x) < 0.5 ? 0.5 * (1.0 + std::cos(2 * kPi * x)) : 0.0;
}

}  // namespace fetrans::synth::detail
