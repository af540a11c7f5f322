#pragma once
/// @file wireframe.hpp
/// What the HTML preview draws a marker set with, derived from the markers alone so that any
/// marker set works: the links of a face wireframe and the axes of the front and side views.

#include <array>
#include <vector>

#include "fetrans/core/types.hpp"

namespace fetrans {

/// Links between markers: each marker to its `neighbours` nearest others, made symmetric,
/// without the links longer than `max_ratio` times the median nearest-neighbour distance (those
/// cross the face: mouth corner to ear), except each marker's link to its nearest neighbour, so
/// that no marker is left alone. Pairs (i, j) with i < j, in increasing order. Markers with a NaN
/// coordinate get no link. In 3D, distances in 3D keep the skull markers, which the front view
/// puts on the forehead, off the face's links.
/// @param points  #markers × dims (2 or 3), a typical frame (e.g. the mean frame)
std::vector<std::array<int, 2>> wireframe_links(const Eigen::Ref<const MatrixXd>& points,
                                                int neighbours = 3, double max_ratio = 3.0);

/// One view of the preview: the data axis drawn to the right and the one drawn up, each with a
/// sign (+1 or −1) applied before drawing.
struct ViewAxes {
  int right_axis = 0;
  int up_axis = 1;
  int right_sign = 1;
  int up_sign = 1;
};

/// The front view and (for 3D) the side view of a face whose markers are `points`. The depth
/// axis is the one along which the markers spread least; the up axis is z when depth is not z
/// (the z-up mocap convention), else y (the y-up convention of the synthetic corpus); the side
/// view shows depth to the right. 2D data: x right, y up, and no side view.
/// @param points  #markers × dims (2 or 3), a typical frame; NaN rows are ignored
std::vector<ViewAxes> view_axes(const Eigen::Ref<const MatrixXd>& points);

}  // namespace fetrans
