#include "fetrans/io/csv.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <unordered_map>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "text_util.hpp"

namespace fetrans {

using text_detail::trim;

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

char detect_delimiter(std::string_view header) {
  const auto count = [&](char c) { return std::count(header.begin(), header.end(), c); };
  const auto commas = count(','), semicolons = count(';'), tabs = count('\t');
  if (tabs > commas && tabs >= semicolons) return '\t';
  if (semicolons > commas) return ';';
  return ',';
}

std::string unquoted(std::string_view cell) {
  cell = trim(cell);
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') cell = cell.substr(1, cell.size() - 2);
  return std::string(trim(cell));
}

// Millimetres per unit from a trailing `_mm`, `_cm`, `_m` or `_in` word of the file name.
double units_from_file_name(const std::string& source) {
  const std::string stem = std::filesystem::path(source).stem().string();
  const auto underscore = stem.rfind('_');
  if (underscore == std::string::npos) return 1.0;
  const std::string word = lower(stem.substr(underscore + 1));
  const double factor = text_detail::millimetres_per_unit(word);
  return word.empty() || factor == 0.0 ? 1.0 : factor;
}

struct Mapping {
  int dims = 3;
  std::vector<std::string> markers;
  std::vector<int> column_marker;  // per column: marker index, or -1 when not a coordinate
  std::vector<int> column_axis;
  std::size_t time_column = std::string::npos;
  std::size_t success_column = std::string::npos;
  bool pixels = false;  // OpenFace 2D: leave the units alone
};

// The column of `name`, or npos.
std::size_t find_column(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? std::string::npos : static_cast<std::size_t>(it - names.begin());
}

Mapping openface(const std::vector<std::string>& names, bool three_d, const std::string& source) {
  Mapping map;
  map.dims = three_d ? 3 : 2;
  map.pixels = !three_d;
  map.column_marker.assign(names.size(), -1);
  map.column_axis.assign(names.size(), -1);
  const char* axes = three_d ? "XYZ" : "xy";
  for (int k = 0;; ++k) {
    std::size_t columns[3];
    bool all = true;
    for (int a = 0; a < map.dims; ++a) {
      columns[a] = find_column(names, std::string(1, axes[a]) + "_" + std::to_string(k));
      all = all && columns[a] != std::string::npos;
    }
    if (!all) break;
    for (int a = 0; a < map.dims; ++a) {
      map.column_marker[columns[a]] = k;
      map.column_axis[columns[a]] = a;
    }
    map.markers.push_back("landmark_" + std::to_string(k));
  }
  if (map.markers.empty())
    throw ParseError(source, ParseError::Line{1},
                     std::string("no OpenFace landmark columns (") + axes[0] + "_0, " + axes[1] + "_0" +
                         (three_d ? ", Z_0" : "") + ")");
  return map;
}

Mapping markers_layout(const std::vector<std::string>& names, std::size_t frame_column,
                       std::size_t time_column, const std::string& source) {
  Mapping map;
  map.column_marker.assign(names.size(), -1);
  map.column_axis.assign(names.size(), -1);
  std::unordered_map<std::string, int> index;
  std::vector<std::array<std::size_t, 3>> axes_of;  // columns of each marker's axes
  bool any_z = false;
  const auto fail = [&](std::size_t c, const std::string& what) {
    return ParseError(source, ParseError::Line{1},
                      "column " + std::to_string(c + 1) + " '" + names[c] + "': " + what);
  };
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (c == frame_column || c == time_column) continue;
    const std::string& name = names[c];
    const char axis = name.size() >= 3 && name[name.size() - 2] == '_'
                          ? static_cast<char>(std::toupper(static_cast<unsigned char>(name.back())))
                          : '\0';
    if (axis != 'X' && axis != 'Y' && axis != 'Z')
      throw fail(c, "expected <marker>_X, <marker>_Y or <marker>_Z (or frame, time)");
    const std::string marker = name.substr(0, name.size() - 2);
    const auto [it, inserted] = index.emplace(marker, static_cast<int>(map.markers.size()));
    if (inserted) {
      map.markers.push_back(marker);
      axes_of.push_back({std::string::npos, std::string::npos, std::string::npos});
    }
    const int a = axis - 'X';
    auto& slot = axes_of[static_cast<std::size_t>(it->second)][static_cast<std::size_t>(a)];
    if (slot != std::string::npos) throw fail(c, "duplicate column (also column " + std::to_string(slot + 1) + ")");
    slot = c;
    any_z = any_z || a == 2;
    map.column_marker[c] = it->second;
    map.column_axis[c] = a;
  }
  map.dims = any_z ? 3 : 2;
  for (std::size_t m = 0; m < map.markers.size(); ++m)
    for (int a = 0; a < map.dims; ++a)
      if (axes_of[m][static_cast<std::size_t>(a)] == std::string::npos)
        throw ParseError(source, ParseError::Line{1},
                         "marker '" + map.markers[m] + "' has no " + std::string(1, static_cast<char>('X' + a)) +
                             " column (" + map.markers[m] + "_" + std::string(1, static_cast<char>('X' + a)) + ")");
  if (map.markers.empty()) throw ParseError(source, ParseError::Line{1}, "no marker columns");
  return map;
}

}  // namespace

namespace {

MotionClip parse_csv_text(const std::string& bytes, const std::string& source, const CsvReadOptions& options) {
  validate(options);
  const std::string text = text_detail::to_utf8(bytes, source);
  const auto lines = text_detail::split_lines(text);
  if (lines.empty() || trim(lines[0]).empty())
    throw ParseError(source, ParseError::Line{1}, "expected a header line (frame,time,<marker>_X,...)");
  const char delimiter = detect_delimiter(lines[0]);
  std::vector<std::string> names;
  for (const auto cell : text_detail::split_fields(lines[0], delimiter)) names.push_back(unquoted(cell));

  std::size_t frame_column = std::string::npos, time_column = std::string::npos;
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::string n = lower(names[c]);
    if (frame_column == std::string::npos && (n == "frame" || n == "frame#")) frame_column = c;
    if (time_column == std::string::npos && (n == "time" || n == "time_s" || n == "timestamp"))
      time_column = c;
  }
  CsvLayout layout = options.layout;
  if (layout == CsvLayout::Auto) {
    const auto has = [&](const char* n) { return find_column(names, n) != std::string::npos; };
    layout = has("X_0") && has("Y_0") && has("Z_0") ? CsvLayout::OpenFace3d
             : has("x_0") && has("y_0")             ? CsvLayout::OpenFace2d
                                                    : CsvLayout::Markers;
  }
  Mapping map;
  if (layout == CsvLayout::Markers) {
    map = markers_layout(names, frame_column, time_column, source);
  } else {
    map = openface(names, layout == CsvLayout::OpenFace3d, source);
    map.success_column = find_column(names, "success");
  }
  map.time_column = time_column;

  double to_mm = 1.0;
  if (!map.pixels)
    to_mm = options.units == "auto" ? units_from_file_name(source)
                                    : text_detail::millimetres_per_unit(options.units);

  MotionClip clip;
  clip.source = source;
  clip.dims = map.dims;
  clip.marker_names = map.markers;
  const Index markers = clip.markers();
  std::vector<double> values;  // row-major while reading, one row per frame
  std::vector<double> times;
  // A row has a cell per column, so the text holds at most size / #columns rows: a wide header
  // over many blank lines must not reserve room for rows that are not there.
  const std::size_t max_rows = std::min(lines.size(), text.size() / std::max<std::size_t>(names.size(), 1) + 1);
  values.reserve(max_rows * static_cast<std::size_t>(markers * map.dims));
  std::vector<double> row(static_cast<std::size_t>(markers * map.dims));
  std::vector<char> gap(static_cast<std::size_t>(markers));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (trim(lines[i]).empty()) continue;
    const auto fail = [&](const std::string& what) {
      return ParseError(source, ParseError::Line{static_cast<std::int64_t>(i + 1)}, what);
    };
    const auto cells = text_detail::split_fields(lines[i], delimiter);
    if (cells.size() != names.size())
      throw fail(std::to_string(cells.size()) + " cells, but the header has " + std::to_string(names.size()) + " columns");
    std::fill(gap.begin(), gap.end(), 0);
    if (map.success_column != std::string::npos && trim(cells[map.success_column]) == "0")
      std::fill(gap.begin(), gap.end(), 1);
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const int m = map.column_marker[c];
      if (m < 0 && c != map.time_column) continue;
      const std::string_view cell = trim(cells[c]);
      double v = 0.0;
      const bool missing = cell.empty() || text_detail::is_nan_cell(cell);
      if (!missing && !text_detail::parse_double(cell, v))
        throw fail("column " + std::to_string(c + 1) + " '" + names[c] + "': " +
                   (text_detail::is_non_finite_spelling(cell) ? "non-finite " : "not a number ") + "'" +
                   std::string(cell) + "'");
      if (c == map.time_column) {
        if (missing) throw fail("column " + std::to_string(c + 1) + " '" + names[c] + "': no time");
        times.push_back(v);
        if (m < 0) continue;
      }
      if (missing) gap[static_cast<std::size_t>(m)] = 1;
      row[static_cast<std::size_t>(m * map.dims + map.column_axis[c])] = v * to_mm;
    }
    for (Index m = 0; m < markers; ++m)
      if (gap[static_cast<std::size_t>(m)])
        std::fill_n(row.begin() + m * map.dims, map.dims, nan);
    values.insert(values.end(), row.begin(), row.end());
  }
  const Index frames = static_cast<Index>(values.size() / std::max<std::size_t>(row.size(), 1));
  clip.data = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      values.data(), frames, markers * map.dims);

  clip.fps = 100.0;
  if (options.fps > 0) {
    clip.fps = options.fps;
  } else if (times.size() >= 2) {
    const double span = times.back() - times.front();
    if (!(span > 0))
      throw ParseError(source, ParseError::Line{static_cast<std::int64_t>(lines.size())},
                       "the time column does not increase; give fps");
    double fps = static_cast<double>(times.size() - 1) / span;
    // Times are often printed to a few decimals: snap to a whole rate within 0.1 %.
    if (std::abs(fps - std::round(fps)) < 1e-3 * fps) fps = std::round(fps);
    clip.fps = fps;
  }
  return clip;
}

}  // namespace

MotionClip parse_csv(const std::string& bytes, const std::string& source, const CsvReadOptions& options) {
  return text_detail::with_printable_errors([&] { return parse_csv_text(bytes, source, options); });
}

MotionClip read_csv(const std::string& path, const CsvReadOptions& options) {
  return parse_csv(read_file(path), path, options);
}

std::string format_csv(const MotionClip& clip) {
  clip.validate();
  static const char* axes[] = {"_X", "_Y", "_Z"};
  std::string out;
  out.reserve(static_cast<std::size_t>(clip.data.size()) * 12 + 256);
  out += "frame,time";
  for (const auto& name : clip.marker_names)
    for (int a = 0; a < clip.dims; ++a) out += "," + name + axes[a];
  out += '\n';
  for (Index t = 0; t < clip.frames(); ++t) {
    out += std::to_string(t);
    out += ',';
    text_detail::append_double(out, static_cast<double>(t) / clip.fps);
    for (Index m = 0; m < clip.markers(); ++m) {
      const bool gap = !clip.data.block(t, m * clip.dims, 1, clip.dims).allFinite();
      for (int a = 0; a < clip.dims; ++a) {
        out += ',';
        if (!gap) text_detail::append_double(out, clip.data(t, m * clip.dims + a));
      }
    }
    out += '\n';
  }
  return out;
}

void write_csv(const std::string& path, const MotionClip& clip) {
  write_file_atomically(path, format_csv(clip));
}

}  // namespace fetrans
