#include "fetrans/preprocess/gaps.hpp"

#include <cmath>

#include "detail.hpp"

namespace fetrans {

using preprocess_detail::take_name;

namespace {

// A marker is missing when any of its axes is NaN; the first pass makes that uniform.
bool missing(const MotionClip& clip, Index t, Index m) {
  for (int a = 0; a < clip.dims; ++a)
    if (std::isnan(clip.data(t, m * clip.dims + a))) return true;
  return false;
}

void gaps_of_marker(const MotionClip& clip, Index m, std::vector<Gap>& out) {
  const Index n = clip.frames();
  for (Index t = 0; t < n;) {
    if (!missing(clip, t, m)) {
      ++t;
      continue;
    }
    Gap gap{m, clip.marker_names[static_cast<std::size_t>(m)], t, t};
    while (gap.last + 1 < n && missing(clip, gap.last + 1, m)) ++gap.last;
    out.push_back(gap);
    t = gap.last + 1;
  }
}

}  // namespace

std::vector<Gap> find_gaps(const MotionClip& clip) {
  clip.validate();
  std::vector<Gap> gaps;
  for (Index m = 0; m < clip.markers(); ++m) gaps_of_marker(clip, m, gaps);
  return gaps;
}

GapReport fill_gaps(MotionClip& clip, const GapParams& params) {
  validate(params);
  GapReport report;
  const Index n = clip.frames();
  const int d = clip.dims;
  for (const Gap& gap : find_gaps(clip)) {
    const bool at_start = gap.first == 0, at_end = gap.last == n - 1;
    if ((at_start && at_end) || gap.length() > params.max_gap) {
      clip.data.block(gap.first, gap.marker * d, gap.length(), d).setConstant(NAN);
      report.unfilled.push_back(gap);
      continue;
    }
    if (at_start || at_end) {  // nothing on one side: hold the nearest valid position
      const Index from = at_start ? gap.last + 1 : gap.first - 1;
      for (Index t = gap.first; t <= gap.last; ++t)
        clip.data.block(t, gap.marker * d, 1, d) = clip.data.block(from, gap.marker * d, 1, d);
      report.filled.push_back(gap);
      continue;
    }
    // Two valid frames on each side where the neighbours are valid (cubic), else one.
    const Index before = gap.first - 1, after = gap.last + 1;
    const bool cubic = params.interpolation == Interpolation::Cubic && before >= 1 &&
                       after + 1 < n && !missing(clip, before - 1, gap.marker) &&
                       !missing(clip, after + 1, gap.marker);
    // Knots at times -1, 0 (the frames before) and L+1, L+2 (after), in units of frames.
    const double L = static_cast<double>(gap.length());
    for (int a = 0; a < d; ++a) {
      auto col = clip.data.col(gap.marker * d + a);
      const double y0 = col(before), y1 = col(after);
      // Hermite with end slopes from one-sided differences over the valid neighbours.
      const double m0 = cubic ? y0 - col(before - 1) : (y1 - y0) / (L + 1);
      const double m1 = cubic ? col(after + 1) - y1 : (y1 - y0) / (L + 1);
      for (Index k = 1; k <= gap.length(); ++k) {
        const double u = static_cast<double>(k) / (L + 1), h = L + 1;
        const double u2 = u * u, u3 = u2 * u;
        col(before + k) = (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * m0 +
                          (-2 * u3 + 3 * u2) * y1 + (u3 - u2) * h * m1;
      }
    }
    report.filled.push_back(gap);
  }
  return report;
}

void require_no_gaps(const MotionClip& clip, const std::string& stage,
                     const std::vector<Index>& markers) {
  std::vector<Gap> gaps;
  if (markers.empty()) {
    for (Index m = 0; m < clip.markers(); ++m) gaps_of_marker(clip, m, gaps);
  } else {
    for (Index m : markers) gaps_of_marker(clip, m, gaps);
  }
  if (gaps.empty()) return;
  const Gap& g = gaps.front();
  throw InvalidArgument(stage + ": " + take_name(clip) + " has NaN left in marker '" +
                        g.marker_name + "' at frames " + std::to_string(g.first) + "-" +
                        std::to_string(g.last) + " (" + std::to_string(gaps.size()) +
                        " gap(s) in all)");
}

}  // namespace fetrans
