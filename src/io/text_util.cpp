#include "text_util.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

#include "fetrans/core/errors.hpp"

namespace fetrans::text_detail {

namespace {

void append_utf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out.push_back(static_cast<char>(c));
  } else if (c < 0x800) {
    out.push_back(static_cast<char>(0xc0 | (c >> 6)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
  } else if (c < 0x10000) {
    out.push_back(static_cast<char>(0xe0 | (c >> 12)));
    out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
  } else {
    out.push_back(static_cast<char>(0xf0 | (c >> 18)));
    out.push_back(static_cast<char>(0x80 | ((c >> 12) & 0x3f)));
    out.push_back(static_cast<char>(0x80 | ((c >> 6) & 0x3f)));
    out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
  }
}

std::string from_utf16(const std::string& bytes, bool big_endian, const std::string& source) {
  std::string out;
  out.reserve(bytes.size() / 2);
  std::int64_t line = 1;
  const auto unit = [&](std::size_t i) -> std::uint32_t {
    const auto a = static_cast<unsigned char>(bytes[i]), b = static_cast<unsigned char>(bytes[i + 1]);
    return big_endian ? (a << 8) | b : (b << 8) | a;
  };
  if (bytes.size() % 2 != 0)
    throw ParseError(source, ParseError::ByteOffset{static_cast<std::int64_t>(bytes.size() - 1)},
                     "UTF-16 text with an odd number of bytes");
  for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
    std::uint32_t c = unit(i);
    if (c >= 0xd800 && c < 0xdc00) {
      if (i + 3 >= bytes.size() || unit(i + 2) < 0xdc00 || unit(i + 2) >= 0xe000)
        throw ParseError(source, ParseError::Line{line}, "unpaired UTF-16 surrogate");
      c = 0x10000 + ((c - 0xd800) << 10) + (unit(i + 2) - 0xdc00);
      i += 2;
    } else if (c >= 0xdc00 && c < 0xe000) {
      throw ParseError(source, ParseError::Line{line}, "unpaired UTF-16 surrogate");
    }
    if (c == '\n') ++line;
    append_utf8(out, c);
  }
  return out;
}

void check_utf8(const std::string& text, const std::string& source) {
  std::int64_t line = 1;
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = s[i];
    if (c < 0x80) {
      line += c == '\n';
      ++i;
      continue;
    }
    const int extra = (c & 0xe0) == 0xc0 ? 1 : (c & 0xf0) == 0xe0 ? 2 : (c & 0xf8) == 0xf0 ? 3 : -1;
    bool ok = extra > 0;
    for (int k = 1; ok && k <= extra; ++k) ok = i + k < n && (s[i + k] & 0xc0) == 0x80;
    // Well-formed sequences only (Unicode table 3-7): no overlong forms, no UTF-16 surrogates
    // (ED A0..BF), nothing past U+10FFFF.
    if (ok) {
      const unsigned char next = s[i + 1];
      ok = c >= 0xc2 && c <= 0xf4 && !(c == 0xe0 && next < 0xa0) && !(c == 0xed && next >= 0xa0) &&
           !(c == 0xf0 && next < 0x90) && !(c == 0xf4 && next >= 0x90);
    }
    if (!ok)
      throw ParseError(source, ParseError::Line{line},
                       "invalid UTF-8 (byte " + std::to_string(i) +
                           "); save the file as UTF-8 or UTF-16 with a byte order mark");
    i += static_cast<std::size_t>(extra) + 1;
  }
}

}  // namespace

std::string to_utf8(const std::string& bytes, const std::string& source) {
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
  if (bytes.size() >= 2 && b(0) == 0xff && b(1) == 0xfe) return from_utf16(bytes, false, source);
  if (bytes.size() >= 2 && b(0) == 0xfe && b(1) == 0xff) return from_utf16(bytes, true, source);
  std::string text = bytes.size() >= 3 && b(0) == 0xef && b(1) == 0xbb && b(2) == 0xbf
                         ? bytes.substr(3)
                         : bytes;
  check_utf8(text, source);
  return text;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || text[i] == '\r') {
      lines.push_back(text.substr(start, i - start));
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      start = i + 1;
    }
  }
  if (start < text.size()) lines.push_back(text.substr(start));
  return lines;
}

std::string_view trim(std::string_view text) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && space(text.front())) text.remove_prefix(1);
  while (!text.empty() && space(text.back())) text.remove_suffix(1);
  return text;
}

bool parse_double(std::string_view text, double& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars refuses '+'
  if (text.empty()) return false;
  double v = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
  // from_chars reads "nan" and "inf": both are refused here, callers report them.
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool is_nan_cell(std::string_view text) {
  return text.size() == 3 && std::tolower(static_cast<unsigned char>(text[0])) == 'n' &&
         std::tolower(static_cast<unsigned char>(text[1])) == 'a' &&
         std::tolower(static_cast<unsigned char>(text[2])) == 'n';
}

bool is_non_finite_spelling(std::string_view text) {
  std::string t(trim(text));
  for (auto& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == "nan" || t == "inf" || t == "infinity" || t == "-nan" || t == "1.#inf" ||
         t == "1.#ind" || t == "nan(ind)";
}

std::string format_double(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void append_double(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

std::vector<std::string_view> split_fields(std::string_view line, char delimiter) {
  std::vector<std::string_view> fields;
  if (delimiter == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i >= line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      fields.push_back(line.substr(start, i - start));
    }
    return fields;
  }
  std::size_t start = 0;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i == line.size() || line[i] == delimiter) {
      fields.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  return fields;
}

std::string printable(std::string_view text, bool ascii_only) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f || (ascii_only && c >= 0x80)) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out;
}

ParseError printable(const ParseError& e, bool ascii_only) {
  const std::string detail = printable(e.detail(), ascii_only);
  if (e.line()) return ParseError(e.file(), ParseError::Line{*e.line()}, detail);
  if (e.byte_offset()) return ParseError(e.file(), ParseError::ByteOffset{*e.byte_offset()}, detail);
  return ParseError(e.file(), detail);
}

double millimetres_per_unit(std::string_view units) {
  std::string u(trim(units));
  for (auto& c : u) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (u.empty() || u == "mm" || u == "millimeter" || u == "millimeters" || u == "millimetre" ||
      u == "millimetres")
    return 1.0;
  if (u == "cm" || u == "centimeter" || u == "centimeters" || u == "centimetre" ||
      u == "centimetres")
    return 10.0;
  if (u == "m" || u == "meter" || u == "meters" || u == "metre" || u == "metres") return 1000.0;
  if (u == "in" || u == "inch" || u == "inches") return 25.4;
  return 0.0;
}

}  // namespace fetrans::text_detail
