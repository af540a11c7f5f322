#include "fetrans/preprocess/pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "detail.hpp"
#include "fetrans/core/errors.hpp"

namespace fetrans {

using preprocess_detail::required;
using preprocess_detail::take_name;

namespace {

// The take's markers in the pipeline's order; a marker set that differs is refused by name.
MotionClip in_pipeline_order(const MotionClip& take, const std::vector<std::string>& names,
                             int dims, const char* who) {
  take.validate();
  if (take.dims != dims)
    throw ShapeError(std::string(who) + ": " + take_name(take) + " has " +
                     std::to_string(take.dims) + "D markers; the pipeline was fitted on " +
                     std::to_string(dims) + "D");
  for (const auto& name : names)
    if (take.find_marker(name) < 0)
      throw InvalidArgument(std::string(who) + ": " + take_name(take) + " lacks marker '" + name +
                            "' of the pipeline's marker set (" + std::to_string(names.size()) +
                            " markers)");
  if (take.markers() != static_cast<Index>(names.size())) {
    for (const auto& name : take.marker_names) {
      const auto same = [&](const std::string& n) {
        return n == name || strip_subject_prefix(n) == strip_subject_prefix(name);
      };
      if (std::none_of(names.begin(), names.end(), same))
        throw InvalidArgument(std::string(who) + ": " + take_name(take) + " has marker '" +
                              name + "', which is not in the pipeline's marker set");
    }
  }
  bool same_order = true;
  for (std::size_t k = 0; k < names.size() && same_order; ++k)
    same_order = take.find_marker(names[k]) == static_cast<Index>(k);
  return same_order ? take : take.select(names);
}

}  // namespace

Pipeline::Pipeline(MarkerRoles roles, PipelineParams params)
    : params_(params),
      stabiliser_(std::move(roles), params.stabilise),
      pca_(params.pca),
      normaliser_(params.normalise) {
  validate(params_.gaps);
}

void Pipeline::check_stage(const char* who, bool ready, const char* what) const {
  if (!ready) throw InvalidArgument(std::string(who) + ": " + what + " has not been fitted");
}

void Pipeline::fit_stabiliser(const MotionClip& reference) {
  reference.validate();
  MotionClip filled = reference;
  fill_gaps(filled, params_.gaps);
  stabiliser_.fit(filled);
  marker_names_ = reference.marker_names;
  dims_ = reference.dims;
  find_stable();
}

void Pipeline::find_stable() {
  stable_.clear();
  for (const auto& name : stabiliser_.roles().stable) {
    const auto it = std::find_if(marker_names_.begin(), marker_names_.end(), [&](const auto& n) {
      return n == name || strip_subject_prefix(n) == strip_subject_prefix(name);
    });
    if (it == marker_names_.end())
      throw InvalidArgument("Pipeline: stable marker '" + name + "' is not in the marker set");
    stable_.push_back(static_cast<Index>(it - marker_names_.begin()));
  }
}

PreparedTake Pipeline::prepare(const MotionClip& take) const {
  check_stage("Pipeline::prepare", stabiliser_.fitted(), "the stabiliser");
  PreparedTake out;
  MotionClip clip = in_pipeline_order(take, marker_names_, dims_, "Pipeline::prepare");
  out.gaps = fill_gaps(clip, params_.gaps);
  // A stable marker may stay missing (the others give the pose); any other marker may not.
  std::vector<Index> moving;
  for (Index m = 0; m < clip.markers(); ++m)
    if (std::find(stable_.begin(), stable_.end(), m) == stable_.end()) moving.push_back(m);
  require_no_gaps(clip, "Pipeline::prepare (after gap filling with max_gap " +
                            std::to_string(params_.gaps.max_gap) + ")", moving);
  StabiliseResult s = stabiliser_.apply(clip);
  // In head coordinates a stable marker sits at its reference position: fill what is left.
  for (std::size_t k = 0; k < stable_.size(); ++k) {
    auto block = s.clip.marker(stable_[k]);
    for (Index t = 0; t < block.rows(); ++t)
      if (std::isnan(block(t, 0))) block.row(t) = stabiliser_.reference().row(static_cast<Index>(k));
  }
  out.stabilised = std::move(s.clip);
  out.pose = std::move(s.pose);
  out.interpolated_poses = std::move(s.interpolated);
  return out;
}

void Pipeline::fit_features(const std::vector<MotionClip>& stabilised) {
  check_stage("Pipeline::fit_features", stabiliser_.fitted(), "the stabiliser");
  Index frames = 0;
  for (const auto& clip : stabilised) {
    if (clip.data.cols() != static_cast<Index>(marker_names_.size()) * dims_)
      throw ShapeError("Pipeline::fit_features: " + take_name(clip) + " has " +
                       std::to_string(clip.data.cols()) + " columns; the pipeline's markers " +
                       "need " + std::to_string(marker_names_.size() * dims_));
    require_no_gaps(clip, "Pipeline::fit_features");
    frames += clip.frames();
  }
  MatrixXd stacked(frames, static_cast<Index>(marker_names_.size()) * dims_);
  Index row = 0;
  for (const auto& clip : stabilised) {
    stacked.middleRows(row, clip.frames()) = clip.data;
    row += clip.frames();
  }
  Pca pca(params_.pca);
  pca.fit(stacked);
  Normaliser normaliser(params_.normalise);
  try {
    normaliser.fit(pca.transform(stacked));
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("Pipeline::fit_features: on the PCA coefficients: ") +
                          e.what());
  }
  pca_ = std::move(pca);
  normaliser_ = std::move(normaliser);
}

void Pipeline::fit(const std::vector<MotionClip>& takes, const MotionClip& reference) {
  if (takes.empty()) throw InvalidArgument("Pipeline::fit: no takes given");
  Pipeline next = *this;  // a failed fit leaves this pipeline as it was
  next.fit_stabiliser(reference);
  std::vector<MotionClip> stabilised;
  stabilised.reserve(takes.size());
  for (const auto& take : takes) stabilised.push_back(next.prepare(take).stabilised);
  next.fit_features(stabilised);
  *this = std::move(next);
}

MatrixXd Pipeline::encode(const MotionClip& stabilised) const {
  check_stage("Pipeline::encode", fitted(), "the pipeline");
  if (stabilised.data.cols() != pca_.dims())
    throw ShapeError("Pipeline::encode: " + take_name(stabilised) + " has " +
                     std::to_string(stabilised.data.cols()) + " columns; the PCA expects " +
                     std::to_string(pca_.dims()));
  require_no_gaps(stabilised, "Pipeline::encode");
  return normaliser_.transform(pca_.transform(stabilised.data));
}

MatrixXd Pipeline::decode(const Eigen::Ref<const MatrixXd>& features) const {
  check_stage("Pipeline::decode", fitted(), "the pipeline");
  return pca_.inverse_transform(normaliser_.inverse_transform(features));
}

MatrixXd Pipeline::transform(const MotionClip& take) const {
  return encode(prepare(take).stabilised);
}

MotionClip Pipeline::inverse_transform(const Eigen::Ref<const MatrixXd>& features, double fps,
                                       const HeadPose* pose) const {
  MotionClip out;
  out.dims = dims_;
  out.fps = fps;
  out.marker_names = marker_names_;
  out.data = decode(features);
  out.validate();
  return pose ? apply_head_motion(out, *pose) : out;
}

nlohmann::ordered_json Pipeline::to_json() const {
  check_stage("Pipeline::to_json", fitted(), "the pipeline");
  nlohmann::ordered_json j;
  j["format"] = "fetrans-pipeline";
  j["version"] = kFormatVersion;
  j["markers"] = marker_names_;
  j["dims"] = dims_;
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  stages.push_back({{"stage", "gap_fill"}, {"params", params_to_json(params_.gaps)}});
  for (auto [name, state] : {std::pair<const char*, nlohmann::ordered_json>{"stabilise", stabiliser_.to_json()},
                             {"pca", pca_.to_json()},
                             {"normalise", normaliser_.to_json()}}) {
    nlohmann::ordered_json stage;
    stage["stage"] = name;
    for (auto it = state.begin(); it != state.end(); ++it) stage[it.key()] = it.value();
    stages.push_back(std::move(stage));
  }
  j["stages"] = std::move(stages);
  return j;
}

Pipeline Pipeline::from_json(const nlohmann::json& j) {
  const std::string owner = "Pipeline::from_json";
  if (!j.is_object() || j.value("format", "") != "fetrans-pipeline")
    throw InvalidArgument(owner + ": not a fetrans-pipeline document");
  const auto& version = required(j, "version", owner);
  if (!version.is_number_integer() || version.get<int>() != kFormatVersion)
    throw InvalidArgument(owner + ": format version " + version.dump() +
                          " is not supported (this library reads version " +
                          std::to_string(kFormatVersion) + ")");
  const auto& stages = required(j, "stages", owner);
  const char* order[] = {"gap_fill", "stabilise", "pca", "normalise"};
  if (!stages.is_array() || stages.size() != 4)
    throw InvalidArgument(owner + ": expected the 4 stages gap_fill, stabilise, pca, normalise");
  for (std::size_t k = 0; k < 4; ++k)
    if (!stages[k].is_object() || stages[k].value("stage", "") != order[k])
      throw InvalidArgument(owner + ": stage " + std::to_string(k) + " must be '" + order[k] +
                            "'");
  Pipeline p;
  params_from_json(p.params_.gaps, required(stages[0], "params", owner + ": gap_fill"));
  p.stabiliser_ = Stabiliser::from_json(stages[1]);
  p.pca_ = Pca::from_json(stages[2]);
  p.normaliser_ = Normaliser::from_json(stages[3]);
  p.params_.stabilise = p.stabiliser_.params();
  p.params_.pca = p.pca_.params();
  p.params_.normalise = p.normaliser_.params();
  try {
    p.marker_names_ = required(j, "markers", owner).get<std::vector<std::string>>();
    p.dims_ = required(j, "dims", owner).get<int>();
  } catch (const nlohmann::json::exception&) {
    throw InvalidArgument(owner + ": markers must be an array of names and dims an integer");
  }
  p.find_stable();
  if (p.dims_ != p.stabiliser_.reference().cols() ||
      static_cast<Index>(p.marker_names_.size()) * p.dims_ != p.pca_.dims() ||
      p.pca_.n_components() != p.normaliser_.dims())
    throw InvalidArgument(owner + ": the stages do not fit together (" +
                          std::to_string(p.marker_names_.size()) + " markers of " +
                          std::to_string(p.dims_) + "D, PCA " + std::to_string(p.pca_.dims()) +
                          " -> " + std::to_string(p.pca_.n_components()) + ", normaliser " +
                          std::to_string(p.normaliser_.dims()) + ")");
  return p;
}

}  // namespace fetrans
