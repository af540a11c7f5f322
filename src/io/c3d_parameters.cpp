// The C3D parameter section: the parameter value type and the section's codec.

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "c3d_detail.hpp"

namespace fetrans {

namespace {

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

bool same_name(const std::string& a, const std::string& b) { return upper(a) == upper(b); }

int width_of(C3dType type) { return type == C3dType::Char ? 1 : static_cast<int>(type); }

std::string rtrim(std::string s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  return s;
}

}  // namespace

Index C3dParameter::size() const {
  Index n = 1;
  for (int d : dims) n *= d;
  return n;
}

double C3dParameter::number(Index i) const {
  if (type == C3dType::Char)
    throw InvalidArgument("C3D parameter " + name + " is text, not a number");
  if (i < 0 || i >= size() || static_cast<std::size_t>((i + 1) * width_of(type)) > bytes.size())
    throw InvalidArgument("C3D parameter " + name + ": element " + std::to_string(i) +
                          " out of range (it has " + std::to_string(size()) + ")");
  const std::uint8_t* p = bytes.data() + i * width_of(type);
  switch (type) {
    case C3dType::Byte: return p[0];
    case C3dType::Int16: return static_cast<std::int16_t>(c3d_detail::load_le16(p));
    default: return c3d_detail::bits_to_float(c3d_detail::load_le32(p));
  }
}

std::uint16_t C3dParameter::uint16(Index i) const {
  const double v = number(i);
  if (type == C3dType::Int16) return static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
  // A count stored as a byte or a float: clamped, since casting out-of-range floats is undefined.
  return !(v > 0) ? 0 : v >= 65535 ? 65535 : static_cast<std::uint16_t>(v);
}

std::vector<std::string> C3dParameter::strings() const {
  if (type != C3dType::Char) throw InvalidArgument("C3D parameter " + name + " is not text");
  const std::string all(bytes.begin(), bytes.end());
  if (dims.size() <= 1) return {rtrim(all)};
  const std::size_t width = static_cast<std::size_t>(dims[0]);
  std::vector<std::string> out;
  if (width == 0) return out;
  for (std::size_t at = 0; at + width <= all.size(); at += width)
    out.push_back(rtrim(all.substr(at, width)));
  return out;
}

C3dParameter C3dParameter::text(const std::string& name, const std::vector<std::string>& values,
                                const std::string& description) {
  C3dParameter p;
  p.name = name;
  p.description = description;
  p.type = C3dType::Char;
  std::size_t width = values.empty() ? 0 : 1;  // blank strings still take one character
  for (const auto& v : values) width = std::max(width, v.size());
  if (values.size() == 1) {
    p.dims = {static_cast<int>(width)};
  } else {
    p.dims = {static_cast<int>(width), static_cast<int>(values.size())};
  }
  for (const auto& v : values) {
    p.bytes.insert(p.bytes.end(), v.begin(), v.end());
    p.bytes.insert(p.bytes.end(), width - v.size(), ' ');
  }
  return p;
}

C3dParameter C3dParameter::int16s(const std::string& name, const std::vector<int>& values,
                                  bool scalar, const std::string& description) {
  C3dParameter p;
  p.name = name;
  p.description = description;
  p.type = C3dType::Int16;
  if (!scalar || values.size() != 1) p.dims = {static_cast<int>(values.size())};
  p.bytes.resize(values.size() * 2);
  for (std::size_t i = 0; i < values.size(); ++i)
    c3d_detail::store_le16(p.bytes.data() + 2 * i, static_cast<std::uint16_t>(values[i]));
  return p;
}

C3dParameter C3dParameter::floats(const std::string& name, const std::vector<float>& values,
                                  bool scalar, const std::string& description) {
  C3dParameter p;
  p.name = name;
  p.description = description;
  p.type = C3dType::Float;
  if (!scalar || values.size() != 1) p.dims = {static_cast<int>(values.size())};
  p.bytes.resize(values.size() * 4);
  for (std::size_t i = 0; i < values.size(); ++i)
    c3d_detail::store_le32(p.bytes.data() + 4 * i, c3d_detail::float_to_bits(values[i]));
  return p;
}

const C3dParameter* C3dParameters::find(const std::string& group, const std::string& name) const {
  for (const auto& g : groups) {
    if (!same_name(g.name, group)) continue;
    for (const auto& p : g.parameters)
      if (same_name(p.name, name)) return &p;
  }
  return nullptr;
}

void C3dParameters::set(const std::string& group, C3dParameter parameter) {
  auto g = std::find_if(groups.begin(), groups.end(),
                        [&](const C3dGroup& x) { return same_name(x.name, group); });
  if (g == groups.end()) {
    int id = 0;
    for (const auto& x : groups) id = std::max(id, x.id);
    C3dGroup created;
    created.id = id + 1;
    created.name = upper(group);
    groups.push_back(std::move(created));
    g = groups.end() - 1;
  }
  for (auto& p : g->parameters) {
    if (same_name(p.name, parameter.name)) {
      // Keep the description and lock of the parameter being replaced when the new one has none.
      if (parameter.description.empty()) parameter.description = p.description;
      parameter.locked = parameter.locked || p.locked;
      p = std::move(parameter);
      return;
    }
  }
  g->parameters.push_back(std::move(parameter));
}

void C3dParameters::erase(const std::string& group, const std::string& name) {
  for (auto& g : groups) {
    if (!same_name(g.name, group)) continue;
    g.parameters.erase(std::remove_if(g.parameters.begin(), g.parameters.end(),
                                      [&](const C3dParameter& p) { return same_name(p.name, name); }),
                       g.parameters.end());
  }
}

namespace c3d_detail {

std::string key_of(const std::string& group, const std::string& name) {
  return upper(group) + ":" + upper(name);
}

C3dParameters parse_parameters(const Bytes& bytes, std::int64_t offset, ParameterOffsets& offsets) {
  struct Orphan {
    int group_id;
    C3dParameter parameter;
    std::int64_t data_offset;
  };
  C3dParameters out;
  std::vector<Orphan> parameters;
  for (;;) {
    const std::int64_t record = offset;
    const int name_length = bytes.i8(record, "a parameter record");
    if (name_length == 0) break;
    const int group_id = bytes.i8(record + 1, "a parameter record's group id");
    const int length = std::abs(name_length);
    bytes.need(record + 2, length + 2, "a parameter name and its offset");
    const std::string name(reinterpret_cast<const char*>(bytes.at(record + 2)),
                           static_cast<std::size_t>(length));
    const std::int64_t next_field = record + 2 + length;
    const int next = bytes.i16(next_field, "the offset of the next parameter");
    std::int64_t at = next_field + 2;
    if (group_id < 0) {
      C3dGroup g;
      g.id = -group_id;
      g.name = name;
      g.locked = name_length < 0;
      const int described = bytes.u8(at, "a group description length");
      bytes.need(at + 1, described, "a group description");
      g.description.assign(reinterpret_cast<const char*>(bytes.at(at + 1)),
                           static_cast<std::size_t>(described));
      for (const auto& existing : out.groups)
        if (existing.id == g.id)
          throw ParseError(bytes.path(), ParseError::ByteOffset{record},
                           "group " + name + " reuses the id " + std::to_string(g.id) +
                               " of group " + existing.name);
      out.groups.push_back(std::move(g));
    } else if (group_id > 0) {
      C3dParameter p;
      p.name = name;
      p.locked = name_length < 0;
      const int type = bytes.i8(at, "a parameter type");
      if (type != -1 && type != 1 && type != 2 && type != 4)
        throw ParseError(bytes.path(), ParseError::ByteOffset{at},
                         "parameter " + name + " has element type " + std::to_string(type) +
                             ", expected -1 (char), 1 (byte), 2 (int16) or 4 (float)");
      p.type = static_cast<C3dType>(type);
      const int ndims = bytes.u8(at + 1, "a parameter's number of dimensions");
      bytes.need(at + 2, ndims, "a parameter's dimensions");
      std::int64_t count = 1;
      for (int d = 0; d < ndims; ++d) {
        p.dims.push_back(*bytes.at(at + 2 + d));
        count *= p.dims.back();  // at most 255^255 would overflow: the bound below stops it early
        if (count > bytes.size())
          throw ParseError(bytes.path(), ParseError::ByteOffset{at + 2 + d},
                           "parameter " + name + " declares more elements than the file has bytes");
      }
      const std::int64_t data_offset = at + 2 + ndims;
      const std::int64_t data_length = count * width_of(p.type);
      bytes.need(data_offset, data_length, "parameter data");
      p.bytes.resize(static_cast<std::size_t>(data_length));
      // Store the data in Intel order whatever the file's processor.
      if (p.type == C3dType::Int16) {
        for (std::int64_t i = 0; i < count; ++i)
          store_le16(p.bytes.data() + 2 * i,
                     static_cast<std::uint16_t>(bytes.i16(data_offset + 2 * i, "int16 data")));
      } else if (p.type == C3dType::Float) {
        for (std::int64_t i = 0; i < count; ++i)
          store_le32(p.bytes.data() + 4 * i,
                     float_to_bits(bytes.f32(data_offset + 4 * i, "float data")));
      } else if (data_length > 0) {
        std::memcpy(p.bytes.data(), bytes.at(data_offset), static_cast<std::size_t>(data_length));
      }
      const std::int64_t description_at = data_offset + data_length;
      const int described = bytes.u8(description_at, "a parameter description length");
      bytes.need(description_at + 1, described, "a parameter description");
      p.description.assign(reinterpret_cast<const char*>(bytes.at(description_at + 1)),
                           static_cast<std::size_t>(described));
      parameters.push_back({group_id, std::move(p), data_offset});
    } else {
      throw ParseError(bytes.path(), ParseError::ByteOffset{record + 1},
                       "parameter record " + name + " has group id 0");
    }
    if (next == 0) break;
    if (next < 0)
      throw ParseError(bytes.path(), ParseError::ByteOffset{next_field},
                       "negative offset " + std::to_string(next) + " to the next parameter");
    offset = next_field + next;
    if (offset >= bytes.size())
      throw ParseError(bytes.path(), ParseError::ByteOffset{next_field},
                       "the next parameter would start at byte " + std::to_string(offset) +
                           ", past the end of the file (" + std::to_string(bytes.size()) +
                           " bytes)");
  }
  // Parameters may precede their group; attach them afterwards, in file order.
  for (auto& item : parameters) {
    auto g = std::find_if(out.groups.begin(), out.groups.end(),
                          [&](const C3dGroup& x) { return x.id == item.group_id; });
    if (g == out.groups.end()) {
      // A parameter without a group record: keep it in a group named after its number.
      C3dGroup created;
      created.id = item.group_id;
      created.name = "GROUP" + std::to_string(item.group_id);
      out.groups.push_back(std::move(created));
      g = out.groups.end() - 1;
    }
    offsets[key_of(g->name, item.parameter.name)] = item.data_offset;
    g->parameters.push_back(std::move(item.parameter));
  }
  return out;
}

namespace {

void check_fits(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument("C3D writer: " + what);
}

void append_record_name(std::string& out, const std::string& name, bool locked, int group_id) {
  check_fits(!name.empty() && name.size() <= 127,
             "parameter or group name '" + name + "' must have 1 to 127 characters");
  const int length = static_cast<int>(name.size());
  out.push_back(static_cast<char>(locked ? -length : length));
  out.push_back(static_cast<char>(group_id));
  out += name;
}

void append_u16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}

}  // namespace

std::string encode_parameters(const C3dParameters& parameters) {
  std::string out;
  out.push_back(1);
  out.push_back(0x50);
  out.push_back(0);  // number of blocks, set below
  out.push_back(83 + static_cast<int>(Processor::Intel));
  std::int64_t last_offset_field = -1;
  // Each record's offset field points at the start of the record that follows it.
  const auto link_previous = [&] {
    if (last_offset_field < 0) return;
    const std::int64_t distance = static_cast<std::int64_t>(out.size()) - last_offset_field;
    check_fits(distance <= 32767, "a parameter record is longer than 32767 bytes");
    store_le16(reinterpret_cast<std::uint8_t*>(&out[last_offset_field]),
               static_cast<std::uint16_t>(distance));
  };
  for (const auto& g : parameters.groups) {
    check_fits(g.id >= 1 && g.id <= 127, "group " + g.name + " has id " + std::to_string(g.id) +
                                             ", expected 1 to 127");
    link_previous();
    append_record_name(out, g.name, g.locked, -g.id);
    const std::int64_t field = static_cast<std::int64_t>(out.size());
    append_u16(out, 0);
    check_fits(g.description.size() <= 255, "description of group " + g.name + " is too long");
    out.push_back(static_cast<char>(g.description.size()));
    out += g.description;
    last_offset_field = field;
    for (const auto& p : g.parameters) {
      link_previous();
      append_record_name(out, p.name, p.locked, g.id);
      const std::int64_t pfield = static_cast<std::int64_t>(out.size());
      append_u16(out, 0);
      out.push_back(static_cast<char>(static_cast<std::int8_t>(p.type)));
      check_fits(p.dims.size() <= 255, "parameter " + p.name + " has too many dimensions");
      out.push_back(static_cast<char>(p.dims.size()));
      for (int d : p.dims) {
        check_fits(d >= 0 && d <= 255, "parameter " + g.name + ":" + p.name + " has dimension " +
                                           std::to_string(d) + ", expected 0 to 255");
        out.push_back(static_cast<char>(d));
      }
      check_fits(static_cast<Index>(p.bytes.size()) == p.size() * width_of(p.type),
                 "parameter " + g.name + ":" + p.name + " holds " + std::to_string(p.bytes.size()) +
                     " bytes for its dimensions' " + std::to_string(p.size() * width_of(p.type)));
      out.append(reinterpret_cast<const char*>(p.bytes.data()), p.bytes.size());
      check_fits(p.description.size() <= 255, "description of " + p.name + " is too long");
      out.push_back(static_cast<char>(p.description.size()));
      out += p.description;
      last_offset_field = pfield;
    }
  }
  // The last record keeps offset 0, and the zero padding after it reads as the end marker.
  out.push_back(0);
  const std::size_t blocks = (out.size() + 511) / 512;
  check_fits(blocks <= 255, "the parameter section needs " + std::to_string(blocks) +
                                " blocks, more than the 255 a C3D file can declare");
  out.resize(blocks * 512, '\0');
  out[2] = static_cast<char>(blocks);
  return out;
}

}  // namespace c3d_detail
}  // namespace fetrans
