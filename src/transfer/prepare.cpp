#include "fetrans/transfer/prepare.hpp"

#include <algorithm>
#include <cctype>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/lab.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/textgrid.hpp"
#include "fetrans/preprocess/resample.hpp"

namespace fetrans {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

MotionClip load_take(const Corpus& corpus, const Take& take) {
  MotionClip clip = read_motion(corpus.path_of(take.motion_file));
  if (clip.source.empty()) clip.source = corpus.path_of(take.motion_file);
  return clip;
}

// Each take's markers minus its own mean pose: DTW then matches movements rather than the
// emotional take's constant offset (its tonic expression).
MatrixXd centred(const MatrixXd& X) { return X.rowwise() - X.colwise().mean(); }

}  // namespace

MarkerRoles marker_roles(const MarkerSet& marker_set) {
  MarkerRoles roles;
  roles.stable = marker_set.stabilisation;
  return roles;
}

PhonemeTrack read_phone_labels(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".textgrid") return read_textgrid_phones(path);
  if (ext == ".lab") return read_lab(path);
  throw InvalidArgument(path + ": unknown label file type '" + ext + "' (expected .TextGrid or .lab)");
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
    const MotionClip neutral = out.input_side.prepare(load_take(corpus, neutral_take)).stabilised;
    const MotionClip emotional = out.output_side.prepare(load_take(corpus, emotional_take)).stabilised;
    const std::string id = neutral_take.speaker + "_" + neutral_take.sentence_id;

    VectorXd time_map;
    std::string how;
    if (align_params.method != AlignMethod::Dtw) {
      std::string why_not;
      if (neutral_take.label_file.empty() || emotional_take.label_file.empty()) {
        why_not = "no label file for " + (neutral_take.label_file.empty() ? neutral_take.id : emotional_take.id);
      } else {
        try {
          time_map = phoneme_time_map(read_phone_labels(corpus.path_of(neutral_take.label_file)),
                                      read_phone_labels(corpus.path_of(emotional_take.label_file)),
                                      neutral, emotional, align_params.warp);
          how = "labels";
        } catch (const Error& e) {
          if (align_params.method == AlignMethod::Labels) throw;
          why_not = e.what();
        }
      }
      if (how.empty() && align_params.method == AlignMethod::Labels)
        throw InvalidArgument("prepare_pairs: pair " + id + ": " + why_not + " (align: labels)");
      if (how.empty()) how = "dtw (" + why_not + ")";
    } else {
      how = "dtw";
    }
    if (time_map.size() == 0) {
      const DtwResult path = dtw(centred(neutral.data), centred(emotional.data), align_params.dtw);
      time_map = dtw_time_map(path, neutral.frames());
    }
    MotionClip aligned = resample(emotional, time_map, neutral.fps);
    aligned.source = emotional.source;
    out.pairs.push_back({id, neutral, std::move(aligned)});
    out.alignment.push_back(id + ": " + how);
    out.time_maps.push_back(std::move(time_map));
    if (progress) progress(i + 1, take_pairs.size());
  }
  return out;
}

}  // namespace fetrans
