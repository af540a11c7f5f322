#include "fetrans/io/labels.hpp"

#include <cctype>

#include "fetrans/core/errors.hpp"
#include "text_util.hpp"

namespace fetrans {

bool is_silence_label(const std::string& label) {
  std::string s(text_detail::trim(label));
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s.empty() || s == "sil" || s == "sp" || s == "spn";
}

PhonemeTrack without_silence(const PhonemeTrack& track) {
  PhonemeTrack out;
  out.source = track.source;
  for (const auto& interval : track.intervals)
    if (!is_silence_label(interval.label)) out.intervals.push_back(interval);
  return out;
}

std::string strip_stress(const std::string& phone) {
  std::string out = phone;
  while (out.size() > 1 && std::isdigit(static_cast<unsigned char>(out.back()))) out.pop_back();
  return out;
}

PhonemeTrack with_stress_stripped(const PhonemeTrack& track) {
  PhonemeTrack out = track;
  for (auto& interval : out.intervals) interval.label = strip_stress(interval.label);
  return out;
}

void check_track_fits(const PhonemeTrack& track, double duration_s, double tolerance_s) {
  if (track.intervals.empty()) return;
  const double end = track.intervals.back().end;
  if (end > duration_s + tolerance_s)
    throw ParseError(track.source.empty() ? std::string("labels") : track.source,
                     "labels end at " + text_detail::format_double(end) +
                         " s, after the motion's " + text_detail::format_double(duration_s) +
                         " s (tolerance " + text_detail::format_double(tolerance_s) + " s)");
}

}  // namespace fetrans
