// C3D points: the header, the frame layout, and bulk decoding and encoding of the point data.

#include "fetrans/io/c3d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "c3d_detail.hpp"
#include "mapped_file.hpp"
#include "text_util.hpp"
#include "fetrans/io/atomic_file.hpp"

namespace fetrans {

using c3d_detail::Bytes;
using c3d_detail::Decode;
using c3d_detail::Processor;

namespace {

constexpr std::int64_t kBlock = 512;
constexpr std::uint8_t kKey = 0x50;

/// Where the point data is and how it is laid out, from the header and the parameters.
struct Layout {
  std::int64_t points = 0;
  std::int64_t analog_per_frame = 0;  // analog values after each frame's points
  std::int64_t frames = 0;
  std::int64_t first_frame = 1;
  std::int64_t data_offset = 0;
  double scale = 1.0;  // POINT:SCALE: negative = float storage
  double rate = 0.0;
  double to_mm = 1.0;
  bool is_float() const { return scale < 0; }
  std::int64_t word() const { return is_float() ? 4 : 2; }
  std::int64_t frame_bytes() const { return (points * 4 + analog_per_frame) * word(); }
};

struct Parsed {
  C3dParameters parameters;
  c3d_detail::ParameterOffsets offsets;
  Layout layout;
  std::vector<std::string> labels;
};

std::int64_t offset_of(const Parsed& parsed, const char* group, const char* name) {
  const auto it = parsed.offsets.find(c3d_detail::key_of(group, name));
  return it == parsed.offsets.end() ? 0 : it->second;
}

const C3dParameter* numeric(const Parsed& parsed, const Bytes& bytes, const char* group,
                            const char* name) {
  const C3dParameter* p = parsed.parameters.find(group, name);
  if (p && (p->type == C3dType::Char || p->size() < 1))
    throw ParseError(bytes.path(), ParseError::ByteOffset{offset_of(parsed, group, name)},
                     std::string(group) + ":" + name + " should be a number");
  return p;
}

Parsed parse_structure(Bytes& bytes, const C3dReadOptions& options) {
  const std::string& path = bytes.path();
  if (bytes.size() < kBlock)
    throw ParseError(path, ParseError::ByteOffset{bytes.size()},
                     "file of " + std::to_string(bytes.size()) +
                         " bytes is shorter than the 512-byte C3D header");
  if (*bytes.at(1) != kKey)
    throw ParseError(path, ParseError::ByteOffset{1},
                     "expected the C3D key byte 0x50, found " + std::to_string(*bytes.at(1)) +
                         ": not a C3D file");
  const int parameter_block = *bytes.at(0);
  if (parameter_block < 1)
    throw ParseError(path, ParseError::ByteOffset{0}, "parameter section block number is 0");
  const std::int64_t parameter_offset = (parameter_block - 1) * kBlock;
  const int processor = bytes.u8(parameter_offset + 3, "the parameter section header") - 83;
  if (processor < 1 || processor > 3)
    throw ParseError(path, ParseError::ByteOffset{parameter_offset + 3},
                     "unknown processor type " + std::to_string(processor + 83) +
                         ", expected 84 (Intel), 85 (DEC) or 86 (MIPS)");

  Parsed parsed;
  bytes.processor = static_cast<Processor>(processor);
  parsed.parameters = c3d_detail::parse_parameters(bytes, parameter_offset + 4, parsed.offsets);

  Layout& L = parsed.layout;
  const auto* used = numeric(parsed, bytes, "POINT", "USED");
  L.points = used ? used->uint16() : bytes.u16(2, "the header");
  L.analog_per_frame = bytes.u16(4, "the header");
  const auto* scale = numeric(parsed, bytes, "POINT", "SCALE");
  L.scale = scale ? scale->number() : bytes.f32(12, "the header");
  const auto* rate = numeric(parsed, bytes, "POINT", "RATE");
  L.rate = rate ? rate->number() : bytes.f32(20, "the header");
  if (!std::isfinite(L.scale) || L.scale == 0.0)
    throw ParseError(path, ParseError::ByteOffset{scale ? offset_of(parsed, "POINT", "SCALE") : 12},
                     "POINT:SCALE is " + std::to_string(L.scale) + ", expected a non-zero number");
  if (!std::isfinite(L.rate) || L.rate <= 0.0)
    throw ParseError(path, ParseError::ByteOffset{rate ? offset_of(parsed, "POINT", "RATE") : 20},
                     "frame rate is " + std::to_string(L.rate) + ", expected a positive number");

  std::int64_t data_block = bytes.u16(16, "the header");
  if (data_block == 0) {
    const auto* start = numeric(parsed, bytes, "POINT", "DATA_START");
    if (start) data_block = start->uint16();
  }
  if (data_block < 2)
    throw ParseError(path, ParseError::ByteOffset{16},
                     "data start block is " + std::to_string(data_block) + ", expected 2 or more");
  L.data_offset = (data_block - 1) * kBlock;

  // Frame count: the header's uint16 frame numbers, POINT:FRAMES, and past 65535 frames
  // POINT:LONG_FRAMES or Vicon's TRIAL:ACTUAL_*_FIELD (pairs of uint16: low word, high word).
  const std::int64_t first = bytes.u16(6, "the header");
  const std::int64_t last = bytes.u16(8, "the header");
  L.first_frame = first;
  L.frames = last >= first ? last - first + 1 : 0;
  if (const auto* frames = numeric(parsed, bytes, "POINT", "FRAMES")) L.frames = frames->uint16();
  if (const auto* long_frames = numeric(parsed, bytes, "POINT", "LONG_FRAMES")) {
    const double n = long_frames->type == C3dType::Int16 && long_frames->size() >= 2
                         ? long_frames->uint16(0) + 65536.0 * long_frames->uint16(1)
                         : long_frames->number();
    if (!(n >= 0) || n > static_cast<double>(bytes.size()))
      throw ParseError(path, ParseError::ByteOffset{offset_of(parsed, "POINT", "LONG_FRAMES")},
                       "POINT:LONG_FRAMES is " + std::to_string(n) +
                           ", expected a frame count that fits the file");
    L.frames = static_cast<std::int64_t>(n);
  } else if (L.frames >= 65535) {
    const auto* start = numeric(parsed, bytes, "TRIAL", "ACTUAL_START_FIELD");
    const auto* end = numeric(parsed, bytes, "TRIAL", "ACTUAL_END_FIELD");
    if (start && end && start->size() >= 2 && end->size() >= 2) {
      const std::int64_t s = start->uint16(0) + 65536 * std::int64_t(start->uint16(1));
      const std::int64_t e = end->uint16(0) + 65536 * std::int64_t(end->uint16(1));
      if (e < s)
        throw ParseError(path, ParseError::ByteOffset{offset_of(parsed, "TRIAL", "ACTUAL_END_FIELD")},
                         "TRIAL:ACTUAL_END_FIELD (" + std::to_string(e) +
                             ") is before ACTUAL_START_FIELD (" + std::to_string(s) + ")");
      L.first_frame = s;
      L.frames = e - s + 1;
    }
  }

  // Units.
  if (const auto* units = parsed.parameters.find("POINT", "UNITS")) {
    const auto text = units->type == C3dType::Char ? units->strings() : std::vector<std::string>{};
    const std::string u = text.empty() ? std::string() : text[0];
    L.to_mm = text_detail::millimetres_per_unit(u);
    if (L.to_mm == 0.0 || units->type != C3dType::Char)
      throw ParseError(path, ParseError::ByteOffset{offset_of(parsed, "POINT", "UNITS")},
                       "unknown POINT:UNITS '" + u + "', expected mm, cm, m or in");
  }

  // The data must be in the file: checked without overflow for absurd declared counts.
  const std::int64_t available = bytes.size() - L.data_offset;
  const std::int64_t frame_bytes = L.frame_bytes();
  if (options.allow_truncated && available >= 0 && frame_bytes > 0)
    L.frames = std::min(L.frames, available / frame_bytes);
  if (available < 0 || (frame_bytes > 0 && L.frames > available / frame_bytes))
    throw ParseError(path, ParseError::ByteOffset{bytes.size()},
                     std::to_string(L.frames) + " frames of " + std::to_string(L.points) +
                         " points and " + std::to_string(L.analog_per_frame) +
                         " analog values need " + std::to_string(frame_bytes) +
                         " bytes a frame from byte " + std::to_string(L.data_offset) +
                         " (data start block " + std::to_string(data_block) +
                         "), but the file ends at byte " + std::to_string(bytes.size()) +
                         " (allow_truncated reads the whole frames present)");

  // Labels: POINT:LABELS, then LABELS2, LABELS3... for more than 255 points.
  std::vector<std::pair<std::string, std::int64_t>> labels;  // label, byte offset
  for (int k = 1;; ++k) {
    const std::string name = k == 1 ? "LABELS" : "LABELS" + std::to_string(k);
    const auto* p = parsed.parameters.find("POINT", name);
    if (!p) break;
    if (p->type != C3dType::Char)
      throw ParseError(path, ParseError::ByteOffset{offset_of(parsed, "POINT", name.c_str())},
                       "POINT:" + name + " should be text");
    const auto strings = p->strings();
    const std::int64_t width = p->dims.empty() ? 0 : p->dims[0];
    for (std::size_t i = 0; i < strings.size(); ++i) {
      std::string s = strings[i];
      const std::size_t start = s.find_first_not_of(' ');
      labels.emplace_back(start == std::string::npos ? std::string() : s.substr(start),
                          offset_of(parsed, "POINT", name.c_str()) +
                              static_cast<std::int64_t>(i) * width);
    }
  }
  std::unordered_map<std::string, std::int64_t> seen;
  for (std::int64_t m = 0; m < L.points; ++m) {
    std::string label = m < static_cast<std::int64_t>(labels.size()) ? labels[m].first : "";
    const std::int64_t at = m < static_cast<std::int64_t>(labels.size()) ? labels[m].second : 0;
    if (label.empty()) label = "point" + std::to_string(m + 1);  // unlabelled points
    const auto [it, inserted] = seen.emplace(label, m);
    if (!inserted)
      throw ParseError(path, ParseError::ByteOffset{at},
                       "duplicate marker name '" + label + "' (points " +
                           std::to_string(it->second + 1) + " and " + std::to_string(m + 1) + ")");
    parsed.labels.push_back(std::move(label));
  }
  return parsed;
}

// Decodes the points (and residuals and analog values when asked) of every frame.
template <Processor P>
void decode_frames(const Bytes& bytes, const Layout& L, MatrixXd& xyz, MatrixXf* residuals,
                   MatrixXf* analog) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double coordinate_scale = (L.is_float() ? 1.0 : L.scale) * L.to_mm;
  const double residual_scale = std::abs(L.scale) * L.to_mm;
  const std::int64_t frame_bytes = L.frame_bytes();
  const std::int64_t point_bytes = 4 * L.word();
  for (std::int64_t t = 0; t < L.frames; ++t) {
    const std::uint8_t* frame = bytes.at(L.data_offset + t * frame_bytes);
    for (std::int64_t m = 0; m < L.points; ++m) {
      const std::uint8_t* p = frame + m * point_bytes;
      double x, y, z;
      int word;  // the 4th word as an integer: camera mask << 8 | residual
      bool gap;
      if (L.is_float()) {
        x = Decode<P>::f32(p);
        y = Decode<P>::f32(p + 4);
        z = Decode<P>::f32(p + 8);
        const float w = Decode<P>::f32(p + 12);
        gap = !(w >= 0.0f) || !std::isfinite(x + y + z);
        word = gap ? -1 : static_cast<int>(std::min(w, 65535.0f));
      } else {
        x = Decode<P>::i16(p);
        y = Decode<P>::i16(p + 2);
        z = Decode<P>::i16(p + 4);
        word = Decode<P>::i16(p + 6);
        gap = word < 0;
      }
      if (gap) {
        xyz(t, 3 * m) = xyz(t, 3 * m + 1) = xyz(t, 3 * m + 2) = nan;
      } else {
        xyz(t, 3 * m) = x * coordinate_scale;
        xyz(t, 3 * m + 1) = y * coordinate_scale;
        xyz(t, 3 * m + 2) = z * coordinate_scale;
      }
      if (residuals)
        (*residuals)(t, m) = gap ? -1.0f : static_cast<float>((word & 0xff) * residual_scale);
    }
    if (analog) {
      const std::uint8_t* a = frame + L.points * point_bytes;
      for (std::int64_t k = 0; k < L.analog_per_frame; ++k)
        (*analog)(t, k) = L.is_float() ? Decode<P>::f32(a + 4 * k) : Decode<P>::i16(a + 2 * k);
    }
  }
}

C3dFile read_points(const std::string& path, const C3dReadOptions& options, bool keep_everything) {
  validate(options);
  const io_detail::MappedFile data(path);
  Bytes bytes(path, data.data(), data.size());
  Parsed parsed = parse_structure(bytes, options);
  const Layout& L = parsed.layout;

  C3dFile file;
  file.first_frame = static_cast<int>(L.first_frame);
  MotionClip& clip = file.clip;
  clip.dims = 3;
  clip.fps = L.rate;
  clip.source = path;
  clip.marker_names = std::move(parsed.labels);
  clip.data.resize(L.frames, L.points * 3);
  MatrixXf* residuals = nullptr;
  MatrixXf* analog = nullptr;
  if (keep_everything) {
    file.residuals.resize(L.frames, L.points);
    residuals = &file.residuals;
    if (L.analog_per_frame > 0) {
      file.analog.resize(L.frames, L.analog_per_frame);
      analog = &file.analog;
    }
    file.parameters = std::move(parsed.parameters);
  }
  switch (bytes.processor) {
    case Processor::Intel: decode_frames<Processor::Intel>(bytes, L, clip.data, residuals, analog); break;
    case Processor::Dec: decode_frames<Processor::Dec>(bytes, L, clip.data, residuals, analog); break;
    case Processor::Mips: decode_frames<Processor::Mips>(bytes, L, clip.data, residuals, analog); break;
  }
  return file;
}

// Names in the messages come from the file: binary, so printed as ASCII.
C3dFile read(const std::string& path, const C3dReadOptions& options, bool keep_everything) {
  return text_detail::with_printable_errors([&] { return read_points(path, options, keep_everything); }, true);
}

double automatic_scale(const MotionClip& clip, const MatrixXf& residuals) {
  double max_coordinate = 0.0;
  for (Index c = 0; c < clip.data.cols(); ++c)
    for (Index t = 0; t < clip.data.rows(); ++t) {
      const double v = std::abs(clip.data(t, c));
      if (v > max_coordinate && std::isfinite(v)) max_coordinate = v;
    }
  double max_residual = 0.0;
  if (residuals.size() > 0) max_residual = std::max(0.0f, residuals.maxCoeff());
  const double scale = std::max(max_coordinate / 32000.0, max_residual / 255.0);
  return scale > 0.0 ? scale : 0.1;  // an all-zero clip: any scale works
}

// Readers such as ezc3d need these to lay out and scale analog samples; files read from disk
// have them, clips built in memory may not.
void add_missing_analog_parameters(C3dParameters& parameters, Index channels, double rate) {
  const auto n = static_cast<std::size_t>(channels);
  if (!parameters.find("ANALOG", "RATE"))
    parameters.set("ANALOG", C3dParameter::floats("RATE", {static_cast<float>(rate)}, true));
  if (!parameters.find("ANALOG", "GEN_SCALE"))
    parameters.set("ANALOG", C3dParameter::floats("GEN_SCALE", {1.0f}, true));
  if (!parameters.find("ANALOG", "SCALE"))
    parameters.set("ANALOG", C3dParameter::floats("SCALE", std::vector<float>(n, 1.0f), false));
  if (!parameters.find("ANALOG", "OFFSET"))
    parameters.set("ANALOG", C3dParameter::int16s("OFFSET", std::vector<int>(n, 0), false));
  if (!parameters.find("ANALOG", "LABELS")) {
    std::vector<std::string> labels;
    for (std::size_t k = 0; k < n; ++k) labels.push_back("A" + std::to_string(k + 1));
    auto p = C3dParameter::text("LABELS", labels);
    p.dims = {p.dims[0], static_cast<int>(n)};
    parameters.set("ANALOG", std::move(p));
  }
  if (!parameters.find("ANALOG", "UNITS")) {
    auto p = C3dParameter::text("UNITS", std::vector<std::string>(n, "V"));
    p.dims = {1, static_cast<int>(n)};
    parameters.set("ANALOG", std::move(p));
  }
}

std::vector<std::string> chunk(const std::vector<std::string>& all, std::size_t from) {
  const std::size_t to = std::min(all.size(), from + 255);
  return std::vector<std::string>(all.begin() + from, all.begin() + to);
}

// POINT:LABELS / DESCRIPTIONS and their continuations, 255 strings a parameter.
void set_string_series(C3dParameters& parameters, const std::string& base,
                       const std::vector<std::string>& values) {
  for (int k = 2; parameters.find("POINT", base + std::to_string(k)); ++k)
    parameters.erase("POINT", base + std::to_string(k));
  std::size_t from = 0;
  int k = 1;
  do {
    auto part = chunk(values, from);
    auto p = C3dParameter::text(k == 1 ? base : base + std::to_string(k), part);
    if (part.size() <= 1) p.dims = {p.dims.empty() ? 0 : p.dims[0], static_cast<int>(part.size())};
    parameters.set("POINT", std::move(p));
    from += 255;
    ++k;
  } while (from < values.size());
}

std::vector<std::string> joined_series(const C3dParameters& parameters, const std::string& base) {
  std::vector<std::string> all;
  for (int k = 1;; ++k) {
    const auto* p = parameters.find("POINT", k == 1 ? base : base + std::to_string(k));
    if (!p || p->type != C3dType::Char) break;
    for (auto& s : p->strings()) all.push_back(std::move(s));
  }
  return all;
}

}  // namespace

MotionClip read_c3d(const std::string& path, const C3dReadOptions& options) {
  return std::move(read(path, options, false).clip);
}

C3dFile read_c3d_file(const std::string& path, const C3dReadOptions& options) {
  return read(path, options, true);
}

namespace {

// The file's bytes; the clip is passed apart from the rest so that write_c3d needs no copy.
std::string encode(const MotionClip& clip, const C3dFile& file, const C3dWriteOptions& options) {
  validate(options);
  clip.validate();
  const std::string where = clip.source.empty() ? std::string("C3D writer") : clip.source;
  if (clip.dims != 3)
    throw ShapeError(where + ": C3D holds 3D points; this clip has " + std::to_string(clip.dims) +
                     " dims");
  const Index frames = clip.frames();
  const Index points = clip.markers();
  if (points > 65535) throw ShapeError(where + ": more than 65535 points");
  if (file.residuals.size() > 0 && (file.residuals.rows() != frames || file.residuals.cols() != points))
    throw ShapeError(where + ": residuals are " + std::to_string(file.residuals.rows()) + " × " +
                     std::to_string(file.residuals.cols()) + ", expected " +
                     std::to_string(frames) + " × " + std::to_string(points));
  if (file.first_frame < 1) throw InvalidArgument(where + ": first_frame must be 1 or more");

  const bool is_float = options.storage == C3dStorage::Float;
  const double scale = options.scale > 0 ? options.scale : automatic_scale(clip, file.residuals);

  C3dParameters parameters = file.parameters;
  // Analog samples, stored in the points' number format.
  Index analog_per_frame = 0;
  Index analog_samples = 0;
  if (file.analog.size() > 0) {
    const auto* used = parameters.find("ANALOG", "USED");
    const Index channels = used && used->type != C3dType::Char ? used->uint16() : 0;
    if (file.analog.rows() != frames || channels == 0 || file.analog.cols() % channels != 0)
      throw ShapeError(where + ": analog data (" + std::to_string(file.analog.rows()) + " × " +
                       std::to_string(file.analog.cols()) + ") does not fit " +
                       std::to_string(frames) + " frames of ANALOG:USED (" +
                       std::to_string(channels) + ") channels; clear it to drop it");
    analog_per_frame = file.analog.cols();
    analog_samples = analog_per_frame / channels;
    add_missing_analog_parameters(parameters, channels, clip.fps * analog_samples);
    if (!is_float) {
      const float lo = file.analog.minCoeff(), hi = file.analog.maxCoeff();
      // Raw analog samples are stored as they are: only whole int16 values survive.
      if (lo < -32768.0f || hi > 32767.0f || !(file.analog.array() == file.analog.array().round()).all())
        throw InvalidArgument(where + ": analog values (" + std::to_string(lo) + " to " +
                              std::to_string(hi) + ") are not all int16 integers, as integer "
                              "storage needs; write float, or clear the analog data");
    }
  } else {
    parameters.set("ANALOG", C3dParameter::int16s("USED", {0}, true, "Number of analog channels"));
  }

  const Index last_frame = file.first_frame + frames - 1;
  parameters.set("POINT", C3dParameter::int16s("USED", {static_cast<int>(points)}, true,
                                               "Number of 3D points"));
  parameters.set("POINT", C3dParameter::floats("SCALE", {static_cast<float>(is_float ? -scale : scale)},
                                               true, "3D scale factor"));
  parameters.set("POINT", C3dParameter::floats("RATE", {static_cast<float>(clip.fps)}, true,
                                               "3D frame rate"));
  parameters.set("POINT", C3dParameter::int16s("FRAMES", {static_cast<int>(std::min<Index>(frames, 65535))},
                                               true, "Number of frames"));
  parameters.set("POINT", C3dParameter::text("UNITS", {"mm"}, "3D units"));
  if (frames > 65535 || parameters.find("POINT", "LONG_FRAMES"))
    parameters.set("POINT", C3dParameter::floats("LONG_FRAMES", {static_cast<float>(frames)}, true,
                                                 "Number of frames"));
  if (frames > 65535 || parameters.find("TRIAL", "ACTUAL_END_FIELD")) {
    const auto split = [](Index v) {
      return std::vector<int>{static_cast<int>(v & 0xffff), static_cast<int>(v >> 16)};
    };
    parameters.set("TRIAL", C3dParameter::int16s("ACTUAL_START_FIELD", split(file.first_frame), false));
    parameters.set("TRIAL", C3dParameter::int16s("ACTUAL_END_FIELD", split(last_frame), false));
  }
  set_string_series(parameters, "LABELS", clip.marker_names);
  auto descriptions = joined_series(parameters, "DESCRIPTIONS");
  if (static_cast<Index>(descriptions.size()) != points)
    descriptions.assign(static_cast<std::size_t>(points), std::string());
  set_string_series(parameters, "DESCRIPTIONS", descriptions);
  // DATA_START depends on the size of the section it is in, which does not depend on its value.
  parameters.set("POINT", C3dParameter::int16s("DATA_START", {0}, true, "Data start block"));
  const std::int64_t parameter_blocks =
      static_cast<std::int64_t>(c3d_detail::encode_parameters(parameters).size()) / kBlock;
  const std::int64_t data_block = 2 + parameter_blocks;
  parameters.set("POINT", C3dParameter::int16s("DATA_START", {static_cast<int>(data_block)}, true));
  const std::string parameter_section = c3d_detail::encode_parameters(parameters);

  const std::int64_t word = is_float ? 4 : 2;
  const std::int64_t frame_bytes = (points * 4 + analog_per_frame) * word;
  const std::int64_t data_bytes = frames * frame_bytes;
  // The file ends with the last frame, not padded to a whole block: readers that count the
  // frames of long takes from the file size (ezc3d) would read the padding as frames.
  const std::int64_t total = (data_block - 1) * kBlock + data_bytes;
  std::string out(static_cast<std::size_t>(total), '\0');
  auto* bytes = reinterpret_cast<std::uint8_t*>(out.data());

  // Header block (all words Intel order).
  bytes[0] = 2;
  bytes[1] = kKey;
  c3d_detail::store_le16(bytes + 2, static_cast<std::uint16_t>(points));
  c3d_detail::store_le16(bytes + 4, static_cast<std::uint16_t>(analog_per_frame));
  c3d_detail::store_le16(bytes + 6, static_cast<std::uint16_t>(std::min<Index>(file.first_frame, 65535)));
  c3d_detail::store_le16(bytes + 8, static_cast<std::uint16_t>(std::min<Index>(last_frame, 65535)));
  c3d_detail::store_le16(bytes + 10, 0);  // maximum interpolation gap
  c3d_detail::store_le32(bytes + 12, c3d_detail::float_to_bits(static_cast<float>(is_float ? -scale : scale)));
  c3d_detail::store_le16(bytes + 16, static_cast<std::uint16_t>(data_block));
  c3d_detail::store_le16(bytes + 18, static_cast<std::uint16_t>(analog_samples));
  c3d_detail::store_le32(bytes + 20, c3d_detail::float_to_bits(static_cast<float>(clip.fps)));
  std::copy(parameter_section.begin(), parameter_section.end(), out.begin() + kBlock);

  const double inverse_scale = 1.0 / scale;
  const bool has_residuals = file.residuals.size() > 0;
  std::uint8_t* data = bytes + (data_block - 1) * kBlock;
  for (Index t = 0; t < frames; ++t) {
    std::uint8_t* frame = data + t * frame_bytes;
    for (Index m = 0; m < points; ++m) {
      std::uint8_t* p = frame + m * 4 * word;
      const double x = clip.data(t, 3 * m), y = clip.data(t, 3 * m + 1), z = clip.data(t, 3 * m + 2);
      const bool gap = !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z);
      int residual_word = gap ? -1 : 0;
      if (!gap && has_residuals) {
        const double r = file.residuals(t, m) * inverse_scale;
        // r < 0 or NaN: the coordinates say the point was seen, so 0. r >= 0 rounds half up.
        residual_word = r >= 0.0 ? static_cast<int>(std::min(255.0, r + 0.5)) : 0;
      }
      if (is_float) {
        c3d_detail::store_le32(p, c3d_detail::float_to_bits(gap ? 0.0f : static_cast<float>(x)));
        c3d_detail::store_le32(p + 4, c3d_detail::float_to_bits(gap ? 0.0f : static_cast<float>(y)));
        c3d_detail::store_le32(p + 8, c3d_detail::float_to_bits(gap ? 0.0f : static_cast<float>(z)));
        c3d_detail::store_le32(p + 12, c3d_detail::float_to_bits(static_cast<float>(residual_word)));
      } else {
        const double v[3] = {x, y, z};
        for (int a = 0; a < 3; ++a) {
          const double q = gap ? 0.0 : std::nearbyint(v[a] * inverse_scale);
          if (q < -32768.0 || q > 32767.0)
            throw InvalidArgument(where + ": marker " + clip.marker_names[m] + " in frame " +
                                  std::to_string(t) + " (" + std::to_string(v[a]) +
                                  " mm) does not fit int16 at scale " + std::to_string(scale) +
                                  "; raise the scale or write float");
          c3d_detail::store_le16(p + 2 * a, static_cast<std::uint16_t>(static_cast<int>(q)));
        }
        c3d_detail::store_le16(p + 6, static_cast<std::uint16_t>(residual_word));
      }
    }
    std::uint8_t* a = frame + points * 4 * word;
    for (Index k = 0; k < analog_per_frame; ++k) {
      const float v = file.analog(t, k);
      if (is_float)
        c3d_detail::store_le32(a + 4 * k, c3d_detail::float_to_bits(v));
      else
        c3d_detail::store_le16(a + 2 * k, static_cast<std::uint16_t>(static_cast<int>(std::lround(v))));
    }
  }
  return out;
}

}  // namespace

std::string encode_c3d(const C3dFile& file, const C3dWriteOptions& options) {
  return encode(file.clip, file, options);
}

void write_c3d_file(const std::string& path, const C3dFile& file, const C3dWriteOptions& options) {
  write_file_atomically(path, encode(file.clip, file, options));
}

void write_c3d(const std::string& path, const MotionClip& clip, const C3dWriteOptions& options) {
  write_file_atomically(path, encode(clip, C3dFile{}, options));
}

}  // namespace fetrans
