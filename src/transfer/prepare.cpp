#include "fetrans/transfer/prepare.hpp"

#include <algorithm>
#include <optional>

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

// align_time_map, with the reason to give when the tracks are missing.
VectorXd time_map(const MotionClip& neutral, const MotionClip& emotional, const PhonemeTrack* neutral_phones,
                  const PhonemeTrack* emotional_phones, const AlignParams& params, std::string why_not,
                  std::string& how) {
  if (params.method == AlignMethod::Dtw) {
    how = "dtw";
  } else {
    if (neutral_phones && emotional_phones) {
      try {
        VectorXd map = phoneme_time_map(*neutral_phones, *emotional_phones, neutral, emotional, params.warp);
        how = "labels";
        return map;
      } catch (const Error& e) {
        if (params.method == AlignMethod::Labels) throw;
        why_not = e.what();
      }
    }
    if (params.method == AlignMethod::Labels) throw InvalidArgument(why_not + " (align: labels)");
    how = "dtw (" + why_not + ")";
  }
  const DtwResult path = dtw(centred(neutral.data), centred(emotional.data), params.dtw);
  return dtw_time_map(path, neutral.frames());
}

// The time map of one pair of corpus takes, through their label files where they have them.
VectorXd align(const Corpus& corpus, const Take& neutral_take, const Take& emotional_take,
               const MotionClip& neutral, const MotionClip& emotional, const AlignParams& params,
               std::string& how) {
  std::optional<PhonemeTrack> neutral_phones, emotional_phones;
  std::string why_not;
  if (params.method != AlignMethod::Dtw) {
    if (neutral_take.label_file.empty() || emotional_take.label_file.empty()) {
      why_not = "no label file for " + (neutral_take.label_file.empty() ? neutral_take.id : emotional_take.id);
    } else {
      try {
        neutral_phones = read_phones(corpus.path_of(neutral_take.label_file));
        emotional_phones = read_phones(corpus.path_of(emotional_take.label_file));
      } catch (const Error& e) {
        if (params.method == AlignMethod::Labels) throw;
        why_not = e.what();
        neutral_phones.reset();
      }
    }
  }
  return time_map(neutral, emotional, neutral_phones ? &*neutral_phones : nullptr,
                  emotional_phones ? &*emotional_phones : nullptr, params, why_not, how);
}

}  // namespace

VectorXd align_time_map(const MotionClip& neutral, const MotionClip& emotional, const PhonemeTrack* neutral_phones,
                        const PhonemeTrack* emotional_phones, const AlignParams& params, std::string& how) {
  validate(params);
  return time_map(neutral, emotional, neutral_phones, emotional_phones, params, "no labels for both takes", how);
}

Corpus hold_out(const Corpus& corpus, const std::vector<std::string>& ids) {
  const auto sentence_of = [](const Take& t) { return t.speaker + "_" + t.sentence_id; };
  std::vector<std::string> sentences;
  for (const auto& id : ids) {
    bool found = false;
    for (const auto& t : corpus.takes)
      if (t.id == id || sentence_of(t) == id || t.id.rfind(id + "_", 0) == 0) {
        sentences.push_back(sentence_of(t));
        found = true;
      }
    if (!found)
      throw InvalidArgument("hold-out: the corpus in '" + corpus.root + "' has no take '" + id +
                            "', no take whose id starts with '" + id + "_' and no speaker_sentence '" + id + "'");
  }
  Corpus out = corpus;
  out.takes.erase(std::remove_if(out.takes.begin(), out.takes.end(),
                                 [&](const Take& t) {
                                   return std::find(sentences.begin(), sentences.end(), sentence_of(t)) !=
                                          sentences.end();
                                 }),
                  out.takes.end());
  return out;
}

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
