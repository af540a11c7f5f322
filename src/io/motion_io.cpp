#include "fetrans/io/motion_io.hpp"

#include <cctype>
#include <filesystem>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/trc.hpp"

namespace fetrans {

MotionFormat motion_format(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".c3d") return MotionFormat::C3d;
  if (ext == ".trc") return MotionFormat::Trc;
  if (ext == ".csv") return MotionFormat::Csv;
  throw InvalidArgument(path + ": unknown motion file extension '" + ext +
                        "', expected .c3d, .trc or .csv");
}

MotionClip read_motion(const std::string& path) {
  switch (motion_format(path)) {
    case MotionFormat::C3d: return read_c3d(path);
    case MotionFormat::Trc: return read_trc(path);
    case MotionFormat::Csv: return read_csv(path);
  }
  return {};
}

void write_motion(const std::string& path, const MotionClip& clip, const C3dWriteOptions& c3d) {
  switch (motion_format(path)) {
    case MotionFormat::C3d: return write_c3d(path, clip, c3d);
    case MotionFormat::Trc: return write_trc(path, clip);
    case MotionFormat::Csv: return write_csv(path, clip);
  }
}

}  // namespace fetrans
