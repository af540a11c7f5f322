#include "fetrans/transfer/prepare.hpp"

#include "fetrans/core/errors.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {

namespace {

MotionClip load_take(const Corpus& corpus, const Take& take) {
  MotionClip clip = read_motion(corpus.path_of(take.motion_file));
  if (clip.source.empty()) clip.source = corpus.path_of(take.motion_file);
  return clip;
}

// Each take's markers minus its own mean pose: DTW then matches movements rather than the
// emotional take's constant offset (its tonic expression).
MatrixXd centred(const MatrixXd& X) { return X.rowwise() - X.colwise().mean(); }

// The time map of one pair (for each neutral frame, its emotional frame); `how` says which
// method made it and, for a fallback to DTW, why.
VectorXd align(const Corpus& corpus, const Take& neutral_take, const Take& emotional_take,
               const MotionClip& neutral, const MotionClip& emotional, const AlignParams& params,
               std::string& how) {
  if (params.method != AlignMethod::Dtw) {
    std::string why_not;
    if (neutral_take.label_file.empty() || emotional_take.label_file.empty()) {
      why_not = "no label file for " + (neutral_take.label_file.empty() ? neutral_take.id : emotional_take.id);
    } else {
      try {
        VectorXd map = phoneme_time_map(read_phones(corpus.path_of(neutral_take.label_file)),
                                        read_phones(corpus.path_of(emotional_take.label_file)),
                                        neutral, emotional, params.warp);
        how = "labels";
        return map;
      } catch (const Error& e) {
        if (params.method == AlignMethod::Labels) throw;
        why_not = e.what();
      }
    }
    if (params.method == AlignMethod::Labels)
      throw InvalidArgument(why_not + " (align: labels)");
    how = "dtw (" + why_not + ")";
  } else {
    how = "dtw";
  }
  const DtwResult path = dtw(centred(neutral.data), centred(emotional.data), params.dtw);
  return dtw_time_map(path, neutral.frames());
}

}  // namespace

MarkerRoles marker_roles(const MarkerSet& marker_set) {
  MarkerRoles roles;
  roles.stable = marker_set.stabilisation;
  return roles;
}

PreparedPairs prepare_pairs(const Corpus& corpus, const std::string& from, const std::string& to,
                            const PipelineParams& pipeline_params, const AlignParams& align_params,
                            const PrepareProgress& progress) {
  validate(align_params);
  const auto take_pairs = pairs(corpus, from, to);
  if (take_pairs.empty())
    throw InvalidArgument("prepare_pairs: the corpus in '" + corpus.root + "' has no (" + from +
                          ", " + to + ") pairs of the same speaker and sentence");
  PreparedPairs out;
  out.reference_take = take_pairs.front().from.id;
  const MarkerRoles roles = marker_roles(corpus.marker_set);
  out.input_side = Pipeline(roles, pipeline_params);
  out.input_side.fit_stabiliser(load_take(corpus, take_pairs.front().from));
  out.output_side = Pipeline(roles, pipeline_params);
  out.output_side.fit_stabiliser(load_take(corpus, take_pairs.front().from));

  for (std::size_t i = 0; i < take_pairs.size(); ++i) {
    const Take& neutral_take = take_pairs[i].from;
    const Take& emotional_take = take_pairs[i].to;
    const std::string id = neutral_take.speaker + "_" + neutral_take.sentence_id;
    try {
      const MotionClip neutral = out.input_side.prepare(load_take(corpus, neutral_take)).stabilised;
      const MotionClip emotional = out.output_side.prepare(load_take(corpus, emotional_take)).stabilised;
      std::string how;
      VectorXd time_map = align(corpus, neutral_take, emotional_take, neutral, emotional, align_params, how);
      MotionClip aligned = resample(emotional, time_map, neutral.fps);
      aligned.source = emotional.source;
      out.pairs.push_back({id, neutral, std::move(aligned)});
      out.alignment.push_back(id + ": " + how);
      out.time_maps.push_back(std::move(time_map));
    } catch (const Error& e) {
      out.skipped.push_back(id + ": " + e.what());
    }
    if (progress) progress(i + 1, take_pairs.size());
  }
  if (out.pairs.empty())
    throw InvalidArgument("prepare_pairs: none of the " + std::to_string(take_pairs.size()) + " (" + from +
                          ", " + to + ") pairs could be used; the first: " + out.skipped.front());
  return out;
}

}  // namespace fetrans
