#pragma once
/// @file capture.hpp
/// What an optical capture does to true marker positions: noise (a fraction of a millimetre),
/// occlusion gaps (short dropouts, most often on the inner lips) and, optionally, swaps of
/// neighbouring markers' labels.

#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans::synth {

struct CaptureSettings {
  double noise_mm = 0.2;   ///< sd of the marker noise per axis
  double gap_rate = 0.02;  ///< dropouts per marker per second (inner lips 6×, lips and lids 2×)
  bool swaps = false;      ///< swap the labels of neighbouring inner lip markers now and then
};

/// Marker noise for a take: #frames × cols, N(0, noise_mm²) per cell.
MatrixXd marker_noise(Index frames, Index cols, double noise_mm, RandomStream& rng);

/// Puts occlusion gaps (NaN in all of a marker's axes) into `data` (#frames × (#markers · dims)).
/// @return the number of gap cells (frame, marker) made
Index add_gaps(MatrixXd& data, int dims, double fps, double gap_rate, RandomStream& rng);

/// Swaps the trajectories of neighbouring inner lip markers for short stretches (a labelling
/// error of the capture software). @return the number of swaps made
Index add_swaps(MatrixXd& data, int dims, double fps, RandomStream& rng);

}  // namespace fetrans::synth
