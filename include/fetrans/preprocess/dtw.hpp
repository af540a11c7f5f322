#pragma once
/// @file dtw.hpp
/// Dynamic time warping of two multi-dimensional sequences (dependent DTW: one warping path for
/// all dimensions, squared Euclidean local cost), used to align an emotional take to its neutral
/// twin where labels are missing.

#include <array>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans {

struct DtwParams {
  double band;
  bool open_end;
  bool derivative;
  FETRANS_PARAMS(DtwParams)
  template <class V>
  void visit(V&& v) {
    v(param("band", band, 0.0)
          .min(0.0)
          .max(1.0)
          .help("Sakoe-Chiba half-width as a fraction of the longer sequence; 0: no band"));
    v(param("open_end", open_end, false)
          .help("let the path end anywhere in the last row (y may run past the end of x)"));
    v(param("derivative", derivative, false)
          .help("match frame-to-frame changes instead of values (derivative DTW): insensitive "
                "to offsets such as a held expression"));
  }
};

/// The optimal warping path and its cost.
struct DtwResult {
  double cost = 0;             ///< accumulated weighted local cost of the path
  double normalised_cost = 0;  ///< cost / (#x frames + #y frames on the path): comparable across ends
  std::vector<std::array<Index, 2>> path;  ///< (i, j) from (0, 0) to the end, monotone
};

/// DTW of x against y with the symmetric step pattern of Sakoe and Chiba (1978) ("symmetric2":
/// D(i,j) = min(D(i−1,j−1) + 2c, D(i−1,j) + c, D(i,j−1) + c), c = ‖x_i − y_j‖², D(0,0) = 2c), whose
/// path weights always sum to #x + #y frames covered. With a band, only the cells within
/// band·max(n, m) of the diagonal from (0, 0) to (n−1, m−1) are computed and stored (widened to
/// the minimum that keeps the band connected); the path memory is one byte per stored cell.
/// With params.derivative, each frame is replaced by its central difference (Keogh and Pazzani
/// 2001, "Derivative dynamic time warping"; one-sided at the ends) before matching.
/// @param x  n × #dims, one row per frame (the neutral take: its end is always matched)
/// @param y  m × #dims (the emotional take; its end is free when params.open_end)
/// Throws ShapeError for empty inputs or different #dims, InvalidArgument for non-finite values.
DtwResult dtw(const Eigen::Ref<const MatrixXd>& x, const Eigen::Ref<const MatrixXd>& y,
              const DtwParams& params = DtwParams());

/// The time map of a path: for each x frame i (0..x_frames−1), the mean y frame matched to it
/// (a fractional y frame index, non-decreasing in i), ready for resample().
VectorXd dtw_time_map(const DtwResult& result, Index x_frames);

}  // namespace fetrans
