#pragma once
/// @file c3d.hpp
/// C3D motion capture files (Vicon, Qualisys, OptiTrack, Optotrak...): reader and writer.
///
/// Reading: Intel, DEC and MIPS processor types; integer and float point storage; POINT:SCALE,
/// RATE, UNITS (mm, cm, m, in: converted to mm), LABELS + LABELS2..., POINT:LONG_FRAMES and
/// Vicon's TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD beyond 65535 frames. A negative 4th word
/// (residual) marks a gap, read as NaN. Analog samples are skipped by read_c3d() and kept by
/// read_c3d_file(). Every offset and count is checked against the file: bad input throws
/// ParseError with the byte offset.
///
/// Writing: Intel processor type, float or integer storage, gaps as XYZ = 0 with a negative
/// 4th word (never NaN), coordinates in mm.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans {

/// Element type of a C3D parameter, with the value the file stores.
enum class C3dType : std::int8_t { Char = -1, Byte = 1, Int16 = 2, Float = 4 };

/// One parameter of a C3D file, its data held in Intel byte order (little-endian, IEEE floats)
/// whatever the processor type of the file it came from.
struct C3dParameter {
  std::string name;  ///< as stored (C3D names are upper case by convention)
  std::string description;
  bool locked = false;
  C3dType type = C3dType::Int16;
  std::vector<int> dims;            ///< empty for a scalar; for text, dims[0] is the string length
  std::vector<std::uint8_t> bytes;  ///< element data, product(dims) × |type| bytes

  /// Number of elements (1 for a scalar).
  Index size() const;
  /// Element i as a number (Byte: 0..255, Int16: signed, Float). Throws InvalidArgument for
  /// text or an index out of range.
  double number(Index i = 0) const;
  /// Element i of an Int16 parameter read as unsigned (C3D counts such as POINT:FRAMES).
  std::uint16_t uint16(Index i = 0) const;
  /// Text as strings of dims[0] characters each, trailing spaces and NULs removed. A scalar or
  /// one-dimensional text gives one string.
  std::vector<std::string> strings() const;

  static C3dParameter text(const std::string& name, const std::vector<std::string>& values,
                           const std::string& description = {});
  static C3dParameter int16s(const std::string& name, const std::vector<int>& values,
                             bool scalar, const std::string& description = {});
  static C3dParameter floats(const std::string& name, const std::vector<float>& values,
                             bool scalar, const std::string& description = {});
};

/// A group of parameters (POINT, ANALOG, TRIAL, ...), in file order.
struct C3dGroup {
  int id = 0;  ///< positive group number as used in the file
  std::string name;
  std::string description;
  bool locked = false;
  std::vector<C3dParameter> parameters;
};

/// The parameter section of a C3D file.
struct C3dParameters {
  std::vector<C3dGroup> groups;

  /// The parameter GROUP:NAME (case-insensitive), or nullptr.
  const C3dParameter* find(const std::string& group, const std::string& name) const;
  /// Adds or replaces GROUP:NAME, creating the group when needed.
  void set(const std::string& group, C3dParameter parameter);
  /// Removes GROUP:NAME when present.
  void erase(const std::string& group, const std::string& name);
};

/// A whole C3D file: the parameters (including groups fetrans does not use, kept on rewrite),
/// the points and their residuals, and the analog samples.
struct C3dFile {
  C3dParameters parameters;
  MotionClip clip;     ///< #frames × (#points · 3), mm, NaN for gaps
  MatrixXf residuals;  ///< #frames × #points in mm, −1 at gaps; empty = 0 for every point seen
  /// #frames × #analog values per frame, as stored (unscaled, no offset); empty = no analog data
  MatrixXf analog;
  int first_frame = 1;  ///< the 1-based number of the first frame
};

/// Options of read_c3d().
struct C3dReadOptions {
  bool allow_truncated;
  FETRANS_PARAMS(C3dReadOptions)
  template <class V>
  void visit(V&& v) {
    v(param("allow_truncated", allow_truncated, false)
          .help("read the whole frames present when the file ends before its declared frame "
                "count (files cut short to save space), instead of refusing it"));
  }
};

/// Point storage of a written C3D file.
enum class C3dStorage { Float, Integer };

/// Options of write_c3d().
struct C3dWriteOptions {
  C3dStorage storage;
  double scale;
  FETRANS_PARAMS(C3dWriteOptions)
  template <class V>
  void visit(V&& v) {
    v(param("storage", storage, C3dStorage::Float)
          .choices({{"float", C3dStorage::Float}, {"integer", C3dStorage::Integer}})
          .help("point storage: float32, or int16 times POINT:SCALE"));
    v(param("scale", scale, 0.0)
          .min(0.0)
          .help("|POINT:SCALE| in mm per unit; 0 chooses max(max|coordinate| / 32000, "
                "max residual / 255) so that coordinates and residuals both fit"));
  }
};

/// Reads the points of a C3D file (analog data skipped). Coordinates in mm, gaps NaN,
/// clip.source = path. Throws IoError when the file cannot be read and ParseError (with the
/// byte offset) when it is not a well-formed C3D file, including a file shorter than its
/// declared frame count (unless options.allow_truncated).
MotionClip read_c3d(const std::string& path, const C3dReadOptions& options = {});

/// Reads everything a rewrite needs to keep: parameters, points, residuals, analog samples.
C3dFile read_c3d_file(const std::string& path, const C3dReadOptions& options = {});

/// Writes a clip (3D markers, mm) to a C3D file atomically, residuals 0 for every point seen.
/// Throws ShapeError for a clip that is not 3D or fails validate(), InvalidArgument for
/// coordinates that do not fit the integer scale, IoError when the file cannot be written.
void write_c3d(const std::string& path, const MotionClip& clip, const C3dWriteOptions& options = {});

/// Writes a C3D file read by read_c3d_file() (and possibly modified) atomically. POINT (USED,
/// SCALE, RATE, DATA_START, FRAMES, LONG_FRAMES, UNITS = mm, LABELS..., DESCRIPTIONS...),
/// ANALOG:USED and TRIAL:ACTUAL_*_FIELD are set from the content; every other parameter is kept.
/// Analog samples are written back when their frame count matches the points (ShapeError
/// otherwise: clear `analog` to drop them).
void write_c3d_file(const std::string& path, const C3dFile& file,
                    const C3dWriteOptions& options = {});

/// The bytes write_c3d_file() writes (for callers that stream or hash them).
std::string encode_c3d(const C3dFile& file, const C3dWriteOptions& options = {});

}  // namespace fetrans
