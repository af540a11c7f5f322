#include "fetrans/io/trc.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "text_util.hpp"

namespace fetrans {

using text_detail::split_fields;
using text_detail::trim;

namespace {

std::string at_column(std::size_t column) { return "column " + std::to_string(column + 1); }

}  // namespace

namespace {

MotionClip parse_trc_text(const std::string& bytes, const std::string& source) {
  const std::string text = text_detail::to_utf8(bytes, source);
  const auto lines = text_detail::split_lines(text);
  const auto fail = [&](std::size_t line_index, const std::string& what) {
    return ParseError(source, ParseError::Line{static_cast<std::int64_t>(line_index + 1)}, what);
  };
  if (lines.empty() || trim(lines[0]).rfind("PathFileType", 0) != 0)
    throw fail(0, "expected a TRC file starting with 'PathFileType'");
  if (lines.size() < 5) throw fail(lines.size(), "expected the five TRC header lines");

  // Line 2 names the values of line 3.
  const auto names = split_fields(lines[1], '\t');
  const auto values = split_fields(lines[2], '\t');
  std::unordered_map<std::string, std::string> header;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    header[std::string(trim(names[i]))] = std::string(trim(values[i]));
  const auto number = [&](const char* key, double& out) {
    const auto it = header.find(key);
    if (it == header.end()) throw fail(1, std::string("expected the header value ") + key);
    if (!text_detail::parse_double(it->second, out))
      throw fail(2, std::string(key) + " is '" + it->second + "', expected a number");
  };
  MotionClip clip;
  clip.source = source;
  clip.dims = 3;
  double frames_declared = 0, markers_declared = 0;
  number("DataRate", clip.fps);
  number("NumFrames", frames_declared);
  number("NumMarkers", markers_declared);
  if (!(clip.fps > 0)) throw fail(2, "DataRate must be positive");
  const auto units = header.find("Units");
  const double to_mm = text_detail::millimetres_per_unit(units == header.end() ? "" : units->second);
  if (to_mm == 0.0) throw fail(2, "unknown Units '" + units->second + "', expected mm, cm, m or in");

  // Line 4: Frame#, Time, then each marker name followed by two empty cells.
  const auto heading = split_fields(lines[3], '\t');
  std::unordered_map<std::string, std::size_t> seen;
  for (std::size_t c = 2; c < heading.size(); ++c) {
    const std::string name(trim(heading[c]));
    if (name.empty()) continue;
    if ((c - 2) % 3 != 0)
      throw fail(3, "marker name '" + name + "' in " + at_column(c) +
                        ", expected names every third column from column 3");
    if (!seen.emplace(name, c).second)
      throw fail(3, "duplicate marker name '" + name + "' (" + at_column(seen[name]) + " and " +
                        at_column(c) + ")");
    clip.marker_names.push_back(name);
  }
  if (static_cast<double>(clip.markers()) != markers_declared)
    throw fail(3, std::to_string(clip.markers()) + " marker names, but NumMarkers is " +
                      text_detail::format_double(markers_declared));

  // Rows: blank lines skipped; short rows leave their last markers as gaps.
  const Index markers = clip.markers();
  const auto limit = static_cast<double>(lines.size());
  if (frames_declared < 0 || frames_declared != std::floor(frames_declared) || frames_declared > limit)
    throw fail(2, "NumFrames is " + text_detail::format_double(frames_declared) + " but the file has " +
                      std::to_string(lines.size()) + " lines");
  const auto frames = static_cast<Index>(frames_declared);
  // The rows are counted before the clip is allocated, so that a NumFrames that the rows do not
  // back (blank lines) allocates nothing.
  Index rows = 0;
  for (std::size_t i = 5; i < lines.size(); ++i)
    if (!trim(lines[i]).empty() && ++rows > frames)
      throw fail(i, "more rows than NumFrames (" + std::to_string(frames) + ")");
  if (rows != frames)
    throw fail(lines.size() - 1, std::to_string(rows) + " rows of data, but NumFrames is " + std::to_string(frames));
  clip.data.setConstant(frames, 3 * markers, std::numeric_limits<double>::quiet_NaN());
  Index t = 0;
  for (std::size_t i = 5; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const auto cells = split_fields(lines[i], '\t');
    if (static_cast<Index>(cells.size()) > 2 + 3 * markers && !trim(cells.back()).empty())
      throw fail(i, std::to_string(cells.size()) + " cells, expected at most " +
                        std::to_string(2 + 3 * markers));
    for (Index m = 0; m < markers; ++m) {
      double xyz[3];
      int present = 0;
      for (int a = 0; a < 3; ++a) {
        const std::size_t c = static_cast<std::size_t>(2 + 3 * m + a);
        const std::string_view cell = c < cells.size() ? trim(cells[c]) : std::string_view();
        if (cell.empty() || text_detail::is_nan_cell(cell)) continue;
        if (!text_detail::parse_double(cell, xyz[a]))
          throw fail(i, at_column(c) + " (" + clip.marker_names[m] + "): " +
                            (text_detail::is_non_finite_spelling(cell) ? "non-finite " : "not a number ") +
                            "'" + std::string(cell) + "'");
        ++present;
      }
      if (present == 3)
        for (int a = 0; a < 3; ++a) clip.data(t, 3 * m + a) = xyz[a] * to_mm;
    }
    ++t;
  }
  return clip;
}

}  // namespace

MotionClip parse_trc(const std::string& bytes, const std::string& source) {
  return text_detail::with_printable_errors([&] { return parse_trc_text(bytes, source); });
}

MotionClip read_trc(const std::string& path) { return parse_trc(read_file(path), path); }

std::string format_trc(const MotionClip& clip, const std::string& file_name) {
  clip.validate();
  if (clip.dims != 3)
    throw ShapeError((clip.source.empty() ? std::string("TRC writer") : clip.source) +
                     ": TRC holds 3D markers; this clip has " + std::to_string(clip.dims) + " dims");
  const std::string rate = text_detail::format_double(clip.fps);
  const std::string frames = std::to_string(clip.frames());
  std::string out;
  out.reserve(static_cast<std::size_t>(clip.data.size()) * 12 + 256);
  out += "PathFileType\t4\t(X/Y/Z)\t" + file_name + "\n";
  out += "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames\n";
  out += rate + "\t" + rate + "\t" + frames + "\t" + std::to_string(clip.markers()) + "\tmm\t" + rate +
         "\t1\t" + frames + "\n";
  out += "Frame#\tTime";
  for (const auto& name : clip.marker_names) out += "\t" + name + "\t\t";
  out += "\n\t";
  for (Index m = 1; m <= clip.markers(); ++m) {
    const std::string k = std::to_string(m);
    out += "\tX" + k + "\tY" + k + "\tZ" + k;
  }
  out += "\n\n";
  for (Index t = 0; t < clip.frames(); ++t) {
    out += std::to_string(t + 1);
    out += '\t';
    text_detail::append_double(out, static_cast<double>(t) / clip.fps);
    for (Index m = 0; m < clip.markers(); ++m) {
      const bool gap = !clip.data.block(t, 3 * m, 1, 3).allFinite();
      for (int a = 0; a < 3; ++a) {
        out += '\t';
        if (!gap) text_detail::append_double(out, clip.data(t, 3 * m + a));
      }
    }
    out += '\n';
  }
  return out;
}

void write_trc(const std::string& path, const MotionClip& clip) {
  write_file_atomically(path, format_trc(clip, std::filesystem::path(path).filename().string()));
}

}  // namespace fetrans
