#include "fetrans/io/lab.hpp"

#include <cctype>
#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "text_util.hpp"

namespace fetrans {

using text_detail::parse_double;
using text_detail::split_fields;
using text_detail::trim;

namespace {

constexpr double kHtkPerSecond = 1e7;    // HTK times are in 100 ns units
constexpr double kTimeTolerance = 1e-7;  // rounding of printed times

bool is_integer(std::string_view s) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

bool is_number(std::string_view s) {
  double v;
  return parse_double(s, v);
}

// The index of the line `#` ending an ESPS header, or npos.
std::size_t esps_header_end(const std::vector<std::string_view>& lines) {
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (trim(lines[i]) == "#") return i;
  return std::string::npos;
}

bool looks_full_context(const std::string& label) {
  const auto minus = label.find('-');
  return minus != std::string::npos && label.find('+', minus) != std::string::npos &&
         (label.find('^') != std::string::npos || label.find("/A:") != std::string::npos);
}

}  // namespace

std::string hts_phone(const std::string& label) {
  if (!looks_full_context(label)) return label;
  const auto minus = label.find('-');
  const auto plus = label.find('+', minus);
  return label.substr(minus + 1, plus - minus - 1);
}

LabFormat sniff_lab(const std::string& text) {
  const auto lines = text_detail::split_lines(text);
  const std::size_t header_end = esps_header_end(lines);
  if (header_end != std::string::npos) {
    for (std::size_t i = header_end + 1; i < lines.size(); ++i) {
      const auto fields = split_fields(lines[i], ' ');
      if (fields.empty()) continue;
      if (is_number(fields[0])) return LabFormat::Esps;
      break;
    }
  }
  for (const auto line : lines) {
    const auto fields = split_fields(line, ' ');
    if (fields.empty()) continue;
    if (fields.size() >= 2 && is_number(fields[0]) && is_number(fields[1])) {
      if (!is_integer(fields[0]) || !is_integer(fields[1])) return LabFormat::Seconds;
      return fields.size() >= 3 && looks_full_context(std::string(fields[2])) ? LabFormat::HtsFullContext
                                                                              : LabFormat::Htk;
    }
    break;
  }
  return LabFormat::Transcript;
}

namespace {

PhonemeTrack parse_lab_text(const std::string& bytes, const std::string& source) {
  const std::string text = text_detail::to_utf8(bytes, source);
  const LabFormat format = sniff_lab(text);
  if (format == LabFormat::Transcript) {
    bool empty = true;
    for (char c : text) empty = empty && std::isspace(static_cast<unsigned char>(c));
    throw ParseError(source, empty ? "empty label file"
                                   : "an untimed transcript (words without times, as the Montreal Forced "
                                     "Aligner takes as input), not a timed label file: align it first and "
                                     "read the aligner's TextGrid");
  }
  const auto lines = text_detail::split_lines(text);
  PhonemeTrack track;
  track.source = source;
  const auto fail = [&](std::size_t i, const std::string& what) {
    return ParseError(source, ParseError::Line{static_cast<std::int64_t>(i + 1)}, what);
  };
  const auto time = [&](std::size_t i, std::string_view field, const char* what) {
    double v;
    if (!parse_double(field, v))
      throw fail(i, std::string(what) + " '" + std::string(field) + "' is " +
                        (text_detail::is_non_finite_spelling(field) ? "not finite" : "not a number"));
    if (v < 0) throw fail(i, std::string(what) + " " + std::string(field) + " is negative");
    return v;
  };
  const auto add = [&](std::size_t i, double start, double end, std::string label) {
    if (end < start - kTimeTolerance)
      throw fail(i, "segment '" + label + "' goes backwards (" + text_detail::format_double(start) +
                        " to " + text_detail::format_double(end) + " s)");
    if (!track.intervals.empty() && start < track.intervals.back().end - kTimeTolerance)
      throw fail(i, "segment '" + label + "' starts at " + text_detail::format_double(start) +
                        " s, before the previous one ends (" +
                        text_detail::format_double(track.intervals.back().end) + " s)");
    track.intervals.push_back({start, std::max(start, end), std::move(label)});
  };

  if (format == LabFormat::Esps) {
    double previous = 0.0;
    for (std::size_t i = esps_header_end(lines) + 1; i < lines.size(); ++i) {
      const auto fields = split_fields(lines[i], ' ');
      if (fields.empty()) continue;
      const double end = time(i, fields[0], "end time");
      // The label is everything after the colour field (it may hold spaces).
      std::string label;
      if (fields.size() >= 3) {
        const auto at = static_cast<std::size_t>(fields[2].data() - lines[i].data());
        label = std::string(trim(lines[i].substr(at)));
      }
      add(i, previous, end, std::move(label));
      previous = end;
    }
    return track;
  }

  // Dividing (not multiplying by 1e-7) gives the double nearest to the decimal time.
  const double per_second = format == LabFormat::Seconds ? 1.0 : kHtkPerSecond;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (trim(lines[i]) == "///") break;  // HTK: the first of several transcriptions
    const auto fields = split_fields(lines[i], ' ');
    if (fields.empty()) continue;
    if (fields.size() < 3)
      throw fail(i, "expected 'start end label', found '" + std::string(trim(lines[i])) + "'");
    const double start = time(i, fields[0], "start time") / per_second;
    const double end = time(i, fields[1], "end time") / per_second;
    const std::string label(fields[2]);
    add(i, start, end, format == LabFormat::HtsFullContext ? hts_phone(label) : label);
  }
  return track;
}

}  // namespace

PhonemeTrack parse_lab(const std::string& bytes, const std::string& source) {
  return text_detail::with_printable_errors([&] { return parse_lab_text(bytes, source); });
}

PhonemeTrack read_lab(const std::string& path) { return parse_lab(read_file(path), path); }

void write_lab(const std::string& path, const PhonemeTrack& track) {
  std::string out;
  double previous_end = 0.0;
  for (std::size_t i = 0; i < track.intervals.size(); ++i) {
    const auto& v = track.intervals[i];
    const std::string where = path + ": interval " + std::to_string(i + 1) + " '" + v.label + "'";
    if (!std::isfinite(v.start) || !std::isfinite(v.end) || v.start < 0 || v.end < v.start)
      throw InvalidArgument(where + " has times that are negative, not finite, or go backwards");
    if (v.start < previous_end - kTimeTolerance) throw InvalidArgument(where + " overlaps the previous one");
    if (v.label.empty() || v.label.find_first_of(" \t\r\n") != std::string::npos)
      throw InvalidArgument(where + ": HTK labels must be non-empty words without spaces");
    previous_end = v.end;
    out += std::to_string(std::llround(v.start * kHtkPerSecond)) + " " + std::to_string(std::llround(v.end * kHtkPerSecond)) +
           " " + v.label + "\n";
  }
  write_file_atomically(path, out);
}

}  // namespace fetrans
