#include "fetrans/io/motion_clip.hpp"

#include <cmath>
#include <unordered_set>

#include "fetrans/core/errors.hpp"

namespace fetrans {

namespace {
std::string in_source(const MotionClip& clip) {
  return clip.source.empty() ? std::string() : " in " + clip.source;
}
}  // namespace

bool MotionClip::is_gap(Index t, Index m) const {
  return std::isnan(data(t, m * dims));
}

Index MotionClip::gap_count() const {
  Index count = 0;
  for (Index m = 0; m < markers(); ++m)
    for (Index t = 0; t < frames(); ++t) count += is_gap(t, m);
  return count;
}

std::string strip_subject_prefix(const std::string& name) {
  const auto colon = name.rfind(':');
  return colon == std::string::npos ? name : name.substr(colon + 1);
}

Index MotionClip::find_marker(const std::string& name) const {
  for (Index m = 0; m < markers(); ++m)
    if (marker_names[m] == name) return m;
  const std::string bare = strip_subject_prefix(name);
  for (Index m = 0; m < markers(); ++m)
    if (strip_subject_prefix(marker_names[m]) == bare) return m;
  return -1;
}

MotionClip MotionClip::select(const std::vector<std::string>& names) const {
  MotionClip out;
  out.dims = dims;
  out.fps = fps;
  out.source = source;
  out.data.resize(frames(), static_cast<Index>(names.size()) * dims);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const Index m = find_marker(names[k]);
    if (m < 0) {
      const std::string where = in_source(*this);
      throw InvalidArgument("marker '" + names[k] + "' is not" +
                            (where.empty() ? " in the take" : where));
    }
    out.data.middleCols(static_cast<Index>(k) * dims, dims) = marker(m);
    out.marker_names.push_back(names[k]);
  }
  return out;
}

void MotionClip::validate() const {
  const std::string where = source.empty() ? "MotionClip" : source;
  if (dims != 2 && dims != 3)
    throw ShapeError(where + ": dims (" + std::to_string(dims) + ") must be 2 or 3");
  if (data.cols() != markers() * dims)
    throw ShapeError(where + ": " + std::to_string(data.cols()) + " columns for " +
                     std::to_string(markers()) + " markers of " + std::to_string(dims) +
                     " dims (expected " + std::to_string(markers() * dims) + ")");
  if (!(fps > 0) || !std::isfinite(fps))
    throw ShapeError(where + ": fps (" + std::to_string(fps) + ") must be positive");
  std::unordered_set<std::string> seen;
  for (const auto& name : marker_names)
    if (!seen.insert(name).second)
      throw ShapeError(where + ": marker name '" + name + "' appears twice");
}

}  // namespace fetrans
