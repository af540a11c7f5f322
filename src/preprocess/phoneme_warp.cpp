#include "fetrans/preprocess/phoneme_warp.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "detail.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/preprocess/dtw.hpp"
#include "fetrans/preprocess/gaps.hpp"

namespace fetrans {

using preprocess_detail::take_name;

namespace {

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

std::string seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f s", t);
  return buffer;
}

std::string track_name(const PhonemeTrack& track) {
  return track.source.empty() ? std::string("an unnamed label track")
                              : "labels '" + track.source + "'";
}

std::vector<std::string> silence_set(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(normalise_phone(item));
  return out;
}

// The non-silence intervals, checked for order and overlap.
std::vector<const LabelInterval*> phones_of(const PhonemeTrack& track,
                                            const std::vector<std::string>& silences) {
  std::vector<const LabelInterval*> phones;
  double previous_end = -INFINITY;
  for (std::size_t k = 0; k < track.intervals.size(); ++k) {
    const LabelInterval& iv = track.intervals[k];
    if (!std::isfinite(iv.start) || !std::isfinite(iv.end) || iv.end < iv.start ||
        iv.start < 0)
      throw InvalidArgument("phoneme_warp: " + track_name(track) + ": interval " +
                            std::to_string(k) + " ('" + iv.label + "') has start " +
                            std::to_string(iv.start) + " and end " + std::to_string(iv.end));
    if (iv.start < previous_end - 1e-9)
      throw InvalidArgument("phoneme_warp: " + track_name(track) + ": interval " +
                            std::to_string(k) + " ('" + iv.label + "') starts at " +
                            seconds(iv.start) + ", before the previous one ends");
    previous_end = iv.end;
    const std::string phone = normalise_phone(iv.label);
    if (phone.empty() || std::find(silences.begin(), silences.end(), phone) != silences.end())
      continue;
    phones.push_back(&iv);
  }
  return phones;
}

void check_coverage(const PhonemeTrack& labels, const MotionClip& take, double tolerance) {
  const double duration = static_cast<double>(take.frames()) / take.fps;
  const double end = labels.intervals.empty() ? 0.0 : labels.intervals.back().end;
  const std::string motion = take_name(take) + " lasts " + seconds(duration) + " (" +
                             std::to_string(take.frames()) + " frames at " +
                             preprocess_detail::format_number(take.fps) + " fps)";
  if (end < duration - tolerance)
    throw InvalidArgument("phoneme_warp: " + track_name(labels) + " end at " + seconds(end) +
                          " but " + motion + ": the label track is shorter than the motion");
  if (end > duration + tolerance)
    throw InvalidArgument("phoneme_warp: " + track_name(labels) + " run to " + seconds(end) +
                          " but " + motion + ": the label track is longer than the motion");
}

}  // namespace

std::string normalise_phone(const std::string& label) {
  std::string s = upper(label);
  s.erase(std::remove_if(s.begin(), s.end(),
                         [](unsigned char c) { return std::isdigit(c) || std::isspace(c); }),
          s.end());
  return s;
}

std::vector<std::array<double, 2>> phone_boundaries(const PhonemeTrack& neutral,
                                                    const PhonemeTrack& emotional,
                                                    const PhonemeWarpParams& params) {
  validate(params);
  const auto silences = silence_set(params.silences);
  const auto pn = phones_of(neutral, silences), pe = phones_of(emotional, silences);
  const std::size_t common = std::min(pn.size(), pe.size());
  for (std::size_t k = 0; k <= common; ++k) {
    if (k == common && pn.size() == pe.size()) break;
    const bool differ = k < common && normalise_phone(pn[k]->label) != normalise_phone(pe[k]->label);
    if (k < common && !differ) continue;
    auto describe = [&](const std::vector<const LabelInterval*>& phones, const PhonemeTrack& t) {
      return k < phones.size() ? "'" + phones[k]->label + "' at " + seconds(phones[k]->start) +
                                     " in " + track_name(t)
                               : "the end of " + track_name(t);
    };
    throw InvalidArgument("phoneme_warp: the phone sequences differ at phone " +
                          std::to_string(k) + " (silences dropped; " + std::to_string(pn.size()) +
                          " neutral and " + std::to_string(pe.size()) + " emotional phones): " +
                          describe(pn, neutral) + " vs " + describe(pe, emotional));
  }
  std::vector<std::array<double, 2>> knots;
  knots.reserve(2 * pn.size());
  for (std::size_t k = 0; k < pn.size(); ++k) {
    for (const auto& knot : {std::array<double, 2>{pn[k]->start, pe[k]->start},
                             std::array<double, 2>{pn[k]->end, pe[k]->end}})
      if (knots.empty() || knot != knots.back()) knots.push_back(knot);
  }
  return knots;
}

VectorXd phoneme_time_map(const PhonemeTrack& neutral_labels, const PhonemeTrack& emotional_labels,
                          const MotionClip& neutral_take, const MotionClip& emotional_take,
                          const PhonemeWarpParams& params) {
  neutral_take.validate();
  emotional_take.validate();
  for (const MotionClip* take : {&neutral_take, &emotional_take})
    if (take->frames() == 0)
      throw InvalidArgument("phoneme_warp: " + take_name(*take) + " has no frames");
  const auto boundaries = phone_boundaries(neutral_labels, emotional_labels, params);
  check_coverage(neutral_labels, neutral_take, params.label_tolerance);
  check_coverage(emotional_labels, emotional_take, params.label_tolerance);

  const double end_n = static_cast<double>(neutral_take.frames()) / neutral_take.fps;
  const double end_e = static_cast<double>(emotional_take.frames()) / emotional_take.fps;
  std::vector<double> kx{0.0}, ky{0.0};  // knots in seconds, clamped to both takes
  for (const auto& b : boundaries) {
    kx.push_back(std::clamp(b[0], kx.back(), end_n));
    ky.push_back(std::clamp(b[1], ky.back(), end_e));
  }
  kx.push_back(end_n);
  ky.push_back(end_e);

  const Index n = neutral_take.frames();
  const double last_e = static_cast<double>(emotional_take.frames() - 1);
  VectorXd map(n);
  std::vector<Index> segment(static_cast<std::size_t>(n));
  for (Index t = 0; t < n; ++t) {
    const double time = static_cast<double>(t) / neutral_take.fps;
    // The knot segment [kx[s], kx[s+1]) holding this time; zero-length segments (a pause in the
    // emotional take only) are never selected, so the division is safe.
    const auto s = static_cast<std::size_t>(
        std::upper_bound(kx.begin(), kx.end(), time) - kx.begin() - 1);
    const double y = s + 1 < kx.size()
                         ? ky[s] + (ky[s + 1] - ky[s]) * (time - kx[s]) / (kx[s + 1] - kx[s])
                         : ky.back();
    map(t) = std::min(y * emotional_take.fps, last_e);
    segment[static_cast<std::size_t>(t)] = static_cast<Index>(s);
  }
  if (!params.dtw_in_segments) return map;

  if (neutral_take.data.cols() != emotional_take.data.cols())
    throw ShapeError("phoneme_warp: " + take_name(neutral_take) + " has " +
                     std::to_string(neutral_take.data.cols()) + " columns but " +
                     take_name(emotional_take) + " has " +
                     std::to_string(emotional_take.data.cols()));
  require_no_gaps(neutral_take, "phoneme_warp (dtw_in_segments)");
  require_no_gaps(emotional_take, "phoneme_warp (dtw_in_segments)");
  for (Index t0 = 0; t0 < n;) {
    Index t1 = t0;
    while (t1 + 1 < n && segment[static_cast<std::size_t>(t1 + 1)] ==
                             segment[static_cast<std::size_t>(t0)])
      ++t1;
    const Index j0 = static_cast<Index>(std::lround(map(t0)));
    const Index j1 = static_cast<Index>(std::lround(map(t1)));
    if (t1 - t0 >= 2 && j1 - j0 >= 2) {
      const DtwResult r = dtw(neutral_take.data.middleRows(t0, t1 - t0 + 1),
                              emotional_take.data.middleRows(j0, j1 - j0 + 1));
      map.segment(t0, t1 - t0 + 1) =
          dtw_time_map(r, t1 - t0 + 1).array() + static_cast<double>(j0);
    }
    t0 = t1 + 1;
  }
  return map;
}

}  // namespace fetrans
