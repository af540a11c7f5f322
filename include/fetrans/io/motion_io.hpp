#pragma once
/// @file motion_io.hpp
/// Reading and writing motion files by their extension: .c3d, .trc, .csv (any case).

#include <string>

#include "fetrans/io/c3d.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// The motion formats fetrans reads and writes.
enum class MotionFormat { C3d, Trc, Csv };

/// The format of `path` from its extension. Throws InvalidArgument naming the path and the
/// extension when it is not .c3d, .trc or .csv.
MotionFormat motion_format(const std::string& path);

/// Reads a motion file with the reader of its format (default options; CSV units and fps
/// automatic, see CsvReadOptions). Coordinates in mm, gaps NaN.
MotionClip read_motion(const std::string& path);

/// Writes a clip with the writer of the format of `path`, atomically. `c3d` applies to .c3d
/// files only. TRC and C3D need a 3D clip (ShapeError otherwise); CSV takes 2D or 3D.
void write_motion(const std::string& path, const MotionClip& clip, const C3dWriteOptions& c3d = {});

}  // namespace fetrans
