#pragma once
// Shared by the libFuzzer targets: a reader must either return a well-formed value or throw a
// fetrans::Error. Any other exception escapes to libFuzzer (reported as a crash, with the input
// saved); a returned value that breaks its invariants aborts through expect().

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"

namespace fetrans::fuzz {

inline void expect(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

/// Runs `read`; fetrans errors are the expected answer to bad input and must say where.
template <class F>
void run(F&& read) {
  try {
    read();
  } catch (const ParseError& e) {
    expect(!e.file().empty(), "a ParseError names its file");
    expect(e.detail().find_first_of(std::string("\n\r\0", 3)) == std::string::npos,
           "a ParseError's message is one line without a NUL");
  } catch (const Error& e) {
    expect(std::string(e.what()).find('\n') == std::string::npos, "an error's message is one line");
  }
}

/// What every reader promises of the clip it returns.
inline void check_clip(const MotionClip& clip) {
  try {
    clip.validate();
  } catch (const Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    expect(false, "a clip read from a file passes validate()");
  }
  // Within a marker, either all axes are NaN (a gap) or none are, and nothing is infinite.
  for (Index m = 0; m < clip.markers(); ++m)
    for (Index t = 0; t < clip.frames(); ++t) {
      const auto p = clip.data.row(t).segment(m * clip.dims, clip.dims);
      const bool gap = std::isnan(p(0));
      for (Index a = 0; a < clip.dims; ++a) {
        expect(std::isnan(p(a)) == gap, "a gap is NaN in every axis of its marker");
        expect(!std::isinf(p(a)), "no infinite coordinate");
      }
    }
}

/// The overlap the label readers accept between neighbours (the rounding of printed times).
constexpr double kTimeTolerance = 1e-7;

/// Intervals are finite, in time order and do not go backwards.
inline void check_intervals(const std::vector<LabelInterval>& intervals) {
  double previous_end = -INFINITY;
  for (const auto& i : intervals) {
    expect(std::isfinite(i.start) && std::isfinite(i.end), "finite label times");
    expect(i.start <= i.end + kTimeTolerance, "no backwards interval");
    expect(!(i.start < previous_end - kTimeTolerance), "intervals in time order");
    previous_end = i.end;
  }
}

}  // namespace fetrans::fuzz
