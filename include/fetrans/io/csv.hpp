#pragma once
/// @file csv.hpp
/// Marker tables as CSV: one row per frame, columns `frame,time,<marker>_X,<marker>_Y[,_Z]...`,
/// and landmark tables from video trackers through a column layout (OpenFace's `x_0..x_67,
/// y_0..y_67` in pixels, or `X_0..X_67, Y_.., Z_..` in mm).

#include <string>

#include "fetrans/core/params.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// How the columns of a CSV file map to markers.
enum class CsvLayout {
  Auto,        ///< OpenFace 3D when X_0/Y_0/Z_0 exist, else OpenFace 2D when x_0/y_0 exist, else markers
  Markers,     ///< <marker>_X, <marker>_Y[, <marker>_Z] for every column but frame and time
  OpenFace2d,  ///< x_k, y_k (pixels, left as they are); other columns ignored
  OpenFace3d,  ///< X_k, Y_k, Z_k (mm); other columns ignored
};

/// Options of read_csv().
struct CsvReadOptions {
  CsvLayout layout;
  std::string units;
  double fps;
  FETRANS_PARAMS(CsvReadOptions)
  template <class V>
  void visit(V&& v) {
    v(param("layout", layout, CsvLayout::Auto)
          .choices({{"auto", CsvLayout::Auto},
                    {"markers", CsvLayout::Markers},
                    {"openface_2d", CsvLayout::OpenFace2d},
                    {"openface_3d", CsvLayout::OpenFace3d}})
          .help("how columns map to markers"));
    v(param("units", units, "auto")
          .choices({{"auto", "auto"}, {"mm", "mm"}, {"cm", "cm"}, {"m", "m"}, {"in", "in"}})
          .help("length unit of the coordinates; auto: a _mm, _cm, _m or _in word at the end "
                "of the file name (take_60fps_cm.csv), else mm"));
    v(param("fps", fps, 0.0)
          .min(0.0)
          .help("frame rate; 0: from the time column (time, time_s or timestamp), else 100"));
  }
};

/// Reads a CSV marker table: coordinates converted to mm (except OpenFace 2D pixels). Empty
/// and NaN cells are gaps (the whole marker in that frame); an OpenFace row with success = 0
/// is a gap for every landmark. Delimiter: comma, or semicolon or tab when the header uses it.
/// Throws ParseError with the file and line (and the column) for unknown columns, duplicate
/// markers, rows of the wrong length, infinities or cells that are not numbers.
MotionClip read_csv(const std::string& path, const CsvReadOptions& options = {});

/// The same from text in memory; `source` names it in errors and gives the units when auto.
MotionClip parse_csv(const std::string& text, const std::string& source,
                     const CsvReadOptions& options = {});

/// Writes `frame,time,<marker>_X,_Y[,_Z]` (mm, frames from 0, time = frame / fps, gaps as empty
/// cells, round-trip precision) atomically. Throws ShapeError for a clip that fails validate().
void write_csv(const std::string& path, const MotionClip& clip);

/// The text write_csv() writes.
std::string format_csv(const MotionClip& clip);

}  // namespace fetrans
