#include "fetrans/preprocess/gaps.hpp"

#include <algorithm>
#include <cmath>

#include "fetrans/model/cd_trainer.hpp"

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

/// The kTrbmNeighbours markers nearest to m (by their mean distance over the frames where both
/// were captured), nearest first; markers never captured together with m are left out.
std::vector<Index> nearest_markers(const MotionClip& clip, const MatrixXd& original, Index m) {
  const int d = clip.dims;
  std::vector<std::pair<double, Index>> by_distance;
  for (Index k = 0; k < clip.markers(); ++k) {
    if (k == m) continue;
    double sum = 0;
    Index count = 0;
    for (Index t = 0; t < clip.frames(); ++t) {
      const auto a = original.block(t, m * d, 1, d), b = original.block(t, k * d, 1, d);
      if (a.allFinite() && b.allFinite()) sum += (a - b).norm(), ++count;
    }
    if (count > 0) by_distance.push_back({sum / static_cast<double>(count), k});
  }
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<Index> out;
  for (std::size_t i = 0; i < by_distance.size() && i < static_cast<std::size_t>(kTrbmNeighbours); ++i)
    out.push_back(by_distance[i].second);
  return out;
}

/// fill_gaps's "trbm" refinement (its comment) of the cubic fill of the gaps `filled`.
/// @param original  the clip's data before filling (NaN where lost)
void refill_with_trbm(MotionClip& clip, const MatrixXd& original, const std::vector<Gap>& filled) {
  const int d = clip.dims;
  const Index n = clip.frames();
  std::vector<Index> markers;
  for (const Gap& g : filled)
    if (g.first > 0 && g.last < n - 1 &&
        std::find(markers.begin(), markers.end(), g.marker) == markers.end())
      markers.push_back(g.marker);
  for (Index m : markers) {
    std::vector<Index> group{m};
    for (Index k : nearest_markers(clip, original, m)) group.push_back(k);
    const Index dims = static_cast<Index>(group.size()) * d;
    // The group's columns: captured (`captured`) and cubic-filled (`Z`, z-scored below).
    MatrixXd Z(n, dims);
    std::vector<bool> complete(static_cast<std::size_t>(n), true);
    for (std::size_t g = 0; g < group.size(); ++g) {
      Z.middleCols(static_cast<Index>(g) * d, d) = clip.data.middleCols(group[g] * d, d);
      for (Index t = 0; t < n; ++t)
        if (!original.block(t, group[g] * d, 1, d).allFinite()) complete[static_cast<std::size_t>(t)] = false;
    }
    if (!Z.allFinite()) continue;  // a neighbour with a gap too long to fill: keep the cubic
    // Training sequences: the runs of complete frames long enough to hold a history.
    SequenceSet<double> runs(0, dims);
    Index training_frames = 0;
    RowVectorXd sum = RowVectorXd::Zero(dims), sum2 = RowVectorXd::Zero(dims);
    for (Index t = 0; t < n;) {
      if (!complete[static_cast<std::size_t>(t)]) {
        ++t;
        continue;
      }
      Index end = t;
      while (end < n && complete[static_cast<std::size_t>(end)]) ++end;
      if (end - t > kTrbmOrder + 1) {
        runs.add(Z.middleRows(t, end - t));
        training_frames += end - t;
        sum += Z.middleRows(t, end - t).colwise().sum();
        sum2 += Z.middleRows(t, end - t).array().square().matrix().colwise().sum();
      }
      t = end;
    }
    if (training_frames < kTrbmMinFrames) continue;
    const double count = static_cast<double>(training_frames);
    const RowVectorXd mean = sum / count;
    const RowVectorXd scale =
        ((sum2 / count).array() - mean.array().square()).max(0.0).sqrt().max(1e-3).matrix();
    Z = (Z.rowwise() - mean).array().rowwise() / scale.array();
    SequenceSet<double> data(0, dims);
    for (Index r = 0; r < runs.size(); ++r)
      data.add((runs.output(r).rowwise() - mean).array().rowwise() / scale.array());
    IotrbmParams mp;
    mp.hidden_units = kTrbmHidden;
    mp.input_order = 1;
    mp.output_order = kTrbmOrder;
    CdParams cp;
    cp.epochs = kTrbmEpochs;
    cp.validation_fraction = 0;
    cp.patience = 0;
    cp.threads = 1;
    const Iotrbm<double> model = CdTrainer<double>(mp, cp).train(data).model;

    const MatrixXd none(n, 0);
    RowVectorXd x(model.history_dims());
    for (const Gap& gap : filled) {
      if (gap.marker != m || gap.first < kTrbmOrder || gap.last >= n - 1) continue;
      // Frame by frame through the gap and one frame past it (for the drift correction).
      RowVectorXd predicted_after;
      for (Index t = gap.first; t <= gap.last + 1; ++t) {
        write_history_row(Z, none, t, 1, kTrbmOrder, x);
        const MatrixXd hat = model.dynamic_biases(x);
        RowVectorXd v = Z.row(t);
        v.head(d) = Z.row(t - 1).head(d);
        RowVectorXd p;
        for (int step = 0; step < kTrbmSteps; ++step) {
          p = hat.rightCols(model.hidden_units());
          p.noalias() += v * model.W();
          p = (1.0 + (-p.array()).exp()).inverse().matrix();
          v.head(d) = hat.row(0).head(d) + p * model.W().topRows(d).transpose();
        }
        if (t <= gap.last)
          Z.row(t).head(d) = v.head(d);
        else
          predicted_after = v.head(d);
      }
      // Remove the mismatch at the far end linearly: k/(L+1) of it at the k-th filled frame.
      const RowVectorXd mismatch = Z.row(gap.last + 1).head(d) - predicted_after;
      const double span = static_cast<double>(gap.length() + 1);
      for (Index k = 1; k <= gap.length(); ++k)
        Z.row(gap.first + k - 1).head(d) += (static_cast<double>(k) / span) * mismatch;
      for (Index t = gap.first; t <= gap.last; ++t)
        clip.data.block(t, m * d, 1, d) = Z.row(t).head(d).array() * scale.head(d).array() +
                                           mean.head(d).array();
    }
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
  const MatrixXd original = params.interpolation == GapMethod::Trbm ? clip.data : MatrixXd();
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
    const bool cubic = params.interpolation != GapMethod::Linear && before >= 1 &&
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
  if (params.interpolation == GapMethod::Trbm) refill_with_trbm(clip, original, report.filled);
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
