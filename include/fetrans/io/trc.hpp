#pragma once
/// @file trc.hpp
/// TRC marker files (OpenSim, Motion Analysis, MotionBuilder): tab-separated text with five
/// header lines (PathFileType; the names DataRate CameraRate NumFrames NumMarkers Units ...;
/// their values; Frame# Time and the marker names; X1 Y1 Z1 ...), then one row per frame.

#include <string>

#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// Reads a TRC file: coordinates converted to mm (Units mm, cm, m or in), fps = DataRate.
/// An empty cell, or NaN, is a gap (the whole marker in that frame). Throws ParseError with the
/// file and line for a malformed header, a row whose frame count disagrees with NumFrames,
/// unknown units, duplicate marker names, infinities or cells that are not numbers.
MotionClip read_trc(const std::string& path);

/// The same from text in memory; `source` names it in errors.
MotionClip parse_trc(const std::string& text, const std::string& source);

/// Writes a 3D clip (mm) as TRC atomically, gaps as empty cells, numbers at round-trip
/// precision. Throws ShapeError for a clip that is not 3D or fails validate().
void write_trc(const std::string& path, const MotionClip& clip);

/// The text write_trc() writes; `file_name` goes into the PathFileType line.
std::string format_trc(const MotionClip& clip, const std::string& file_name);

}  // namespace fetrans
