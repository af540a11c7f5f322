#include "fetrans/synth/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/synth/capture.hpp"
#include "signals.hpp"
#include "streams.hpp"

namespace fetrans::synth {

namespace {

using detail::kPi;
using detail::Purpose;
using detail::Wiggle;
using detail::pulse;

constexpr int C(Control c) { return static_cast<int>(c); }

// Lengthens the last (silent) segment so that the utterance lasts a whole number of frames.
void fit_to_frames(VectorXd& d, double fps) {
  const double total = d.sum();
  const double frames = std::ceil(total * fps - 1e-9);
  d[d.size() - 1] += frames / fps - total;
}

// Frames of a take that lasts `seconds` (a whole number of frames, see fit_to_frames).
Index frame_count(double seconds, double fps) {
  return std::max<Index>(1, static_cast<Index>(std::llround(seconds * fps)));
}

// Per-frame value of a piecewise-linear map through knots (x ascending).
double interpolate(const VectorXd& x, const VectorXd& y, double t) {
  if (t <= x[0]) return y[0];
  const Index n = x.size();
  if (t >= x[n - 1]) return y[n - 1];
  const Index i = static_cast<Index>(std::upper_bound(x.data(), x.data() + n, t) - x.data()) - 1;
  const double span = x[i + 1] - x[i];
  return span > 0 ? y[i] + (t - x[i]) / span * (y[i + 1] - y[i]) : y[i];
}

// The segments and words as label intervals at the given boundaries.
void make_intervals(const std::vector<Segment>& segs, const Sentence& sentence, const VectorXd& b,
                    std::vector<LabelInterval>& phones, std::vector<LabelInterval>& words) {
  phones.clear();
  words.clear();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const double start = b[static_cast<Index>(i)], end = b[static_cast<Index>(i) + 1];
    phones.push_back({start, end, segs[i].phone});
    const int w = segs[i].word;
    const std::string label = w < 0 ? std::string() : sentence.words[static_cast<std::size_t>(w)].text;
    const bool continues = !words.empty() && i > 0 && segs[i - 1].word == w;
    if (continues) words.back().end = end;
    else words.push_back({start, end, label});
  }
}

// Boundaries as a forced aligner finds them: off by about a frame (sd 12 ms), on its 10 ms
// grid, in order, the first and last kept.
VectorXd aligner_boundaries(const VectorXd& bounds, RandomStream& rng) {
  VectorXd aligned = bounds;
  const Index n = aligned.size();
  const double end = bounds[n - 1];
  for (Index i = 1; i + 1 < n; ++i) {
    const double jittered = std::round((bounds[i] + 0.012 * rng.normal()) * 100.0) / 100.0;
    aligned[i] = std::clamp(jittered, aligned[i - 1] + 0.01, end - 0.01 * static_cast<double>(n - 1 - i));
  }
  return aligned;
}

struct Expression {
  MatrixXd controls;       // #frames × kControlCount
  std::vector<Nod> nods;   // head nods on stressed syllables
};

// The tonic expression (slowly fluctuating, a little stronger on stressed syllables) and the
// prosodic gestures: on each stressed syllable a brow gesture and a nod, each with the
// emotion's probability (interpolated from neutral by intensity).
Expression expression_controls(const std::vector<Segment>& segs, const VectorXd& bounds, Index frames,
                               double fps, Emotion emotion, double intensity, double expressivity,
                               RandomStream& tonic_rng, RandomStream& prosody_rng) {
  const EmotionProfile& profile = emotion_profile(emotion);
  const EmotionProfile& calm = emotion_profile(Emotion::Neutral);
  auto towards = [&](double neutral_value, double emotional_value) {
    return std::max(0.0, neutral_value + (emotional_value - neutral_value) * intensity);
  };
  Expression out;
  out.controls = MatrixXd::Zero(frames, kControlCount);
  const Wiggle fluctuation(tonic_rng, 0.1, 0.5);
  const double flash_p = towards(calm.brow_flash_rate, profile.brow_flash_rate);
  const double nod_p = towards(calm.nod_rate, profile.nod_rate);
  const ControlVector flash = intensity > 0 ? profile.flash : calm.flash;
  auto time = [fps](Index f) { return static_cast<double>(f) / fps; };
  auto first_frame = [fps](double t) { return std::max<Index>(0, static_cast<Index>(t * fps)); };
  std::vector<double> stress_times;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    if (!segs[i].stressed) continue;
    const double onset = bounds[static_cast<Index>(i)];
    const double centre = 0.5 * (onset + bounds[static_cast<Index>(i) + 1]);
    stress_times.push_back(centre);
    const bool has_flash = prosody_rng.bernoulli(flash_p);
    const double flash_amp = 0.4 * (0.7 + 0.6 * prosody_rng.uniform());
    const bool has_nod = prosody_rng.bernoulli(nod_p);
    const double nod_amp = 1.5 * (0.6 + 0.8 * prosody_rng.uniform()) * (1.0 + 0.5 * profile.arousal * intensity);
    if (has_flash)
      for (Index f = first_frame(onset - 0.15); f < frames && time(f) < onset + 0.25; ++f)
        out.controls.row(f) += flash_amp * pulse(time(f), onset + 0.05, 0.35) * flash.transpose();
    if (has_nod) out.nods.push_back({centre, 0.4, nod_amp});
  }
  const ControlVector tonic = profile.tonic * (intensity * expressivity);
  if (!tonic.isZero()) {
    VectorXd level = 1.0 + 0.12 * fluctuation.sample(frames, fps).array();
    for (double c : stress_times)
      for (Index f = first_frame(c - 0.2); f < frames && time(f) < c + 0.2; ++f)
        level[f] += 0.15 * pulse(time(f), c, 0.4);
    out.controls += level * tonic.transpose();
  }
  return out;
}

// Spontaneous gestures: blinks (a Poisson process, 80 ms closing and 150 ms opening), brief
// expressions (about one in eight seconds) and a slow drift of brows, corners and cheeks.
MatrixXd spontaneous_controls(Index frames, double fps, double blink_rate, RandomStream& rng) {
  MatrixXd out = MatrixXd::Zero(frames, kControlCount);
  const double duration = static_cast<double>(frames) / fps;
  auto time = [fps](Index f) { return static_cast<double>(f) / fps; };
  auto first_frame = [fps](double t) { return std::max<Index>(0, static_cast<Index>(t * fps)); };
  for (double t = -std::log(rng.uniform()) / blink_rate; t < duration;
       t += 0.4 - std::log(rng.uniform()) / blink_rate) {
    const double amp = 0.9 + 0.1 * rng.uniform();
    for (Index f = first_frame(t); f < frames && time(f) < t + 0.23; ++f) {
      const double dt = time(f) - t;
      const double closing = std::sin(0.5 * kPi * std::clamp(dt / 0.08, 0.0, 1.0));
      const double opening = std::cos(0.5 * kPi * std::clamp((dt - 0.08) / 0.15, 0.0, 1.0));
      const double v = dt < 0.08 ? closing * closing : opening * opening;
      out(f, C(Control::Blink)) = std::max(out(f, C(Control::Blink)), amp * v);
    }
  }
  const Control brief[] = {Control::InnerBrowRaise, Control::OuterBrowRaise, Control::CornerPull,
                           Control::BrowLower, Control::CheekRaise, Control::UpperLipRaise};
  for (double t = -std::log(rng.uniform()) / 0.12; t < duration; t += -std::log(rng.uniform()) / 0.12) {
    const Control c = brief[rng.below(6)];
    const double amp = 0.15 + 0.2 * rng.uniform(), width = 0.4 + 0.6 * rng.uniform();
    for (Index f = first_frame(t - width / 2); f < frames && time(f) < t + width / 2; ++f)
      out(f, C(c)) += amp * pulse(time(f), t, width);
  }
  const Wiggle drift_brow(rng, 0.1, 0.4), drift_corner(rng, 0.1, 0.4), drift_cheek(rng, 0.1, 0.4);
  out.col(C(Control::InnerBrowRaise)) += 0.04 * drift_brow.sample(frames, fps);
  out.col(C(Control::CornerPull)) += 0.04 * drift_corner.sample(frames, fps);
  out.col(C(Control::CheekRaise)) += 0.03 * drift_cheek.sample(frames, fps);
  return out;
}

}  // namespace

const std::vector<std::string>& synth_preset_names() {
  static const std::vector<std::string> names = {"tiny", "default", "paper"};
  return names;
}

SynthParams synth_preset(const std::string& name) {
  SynthParams p;
  if (name == "default") return p;
  if (name == "paper") {
    p.sentences = 539;
    p.emotions = "neutral,happy,sad,angry,fear,surprised,disgusted";
    p.extra_sentences = 0;
    return p;
  }
  if (name == "tiny") {
    p.sentences = 2;
    p.extra_sentences = 1;
    p.extra_emotions = "sad";
    return p;
  }
  throw InvalidArgument("synth: unknown preset '" + name + "' (known: tiny, default, paper)");
}

std::string take_id(const TakeSpec& spec) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "spk%d_sen%03d_%s", spec.speaker, spec.sentence,
                emotion_name(spec.emotion));
  return buffer;
}

SynthGenerator::SynthGenerator(const SynthParams& params) : params_(params) {
  validate(params_);
  const auto primary = parse_emotion_list(params_.emotions);
  const auto extra = parse_emotion_list(params_.extra_emotions);
  if (primary.empty() && (extra.empty() || params_.extra_sentences == 0))
    throw InvalidArgument("SynthParams: emotions ('" + params_.emotions + "') lists no emotion");
  const auto seed = static_cast<std::uint64_t>(params_.seed);
  sentences_ = make_sentences(seed, params_.sentences);
  for (const Sentence& s : sentences_) segments_.push_back(utterance_segments(s, seed));
  for (int k = 0; k < params_.speakers; ++k) rigs_.emplace_back(speaker_face(seed, k));
  for (int k = 0; k < params_.speakers; ++k)
    for (int s = 0; s < params_.sentences; ++s) {
      for (Emotion e : primary) takes_.push_back({k, s, e});
      if (s < params_.extra_sentences)
        for (Emotion e : extra)
          if (std::find(primary.begin(), primary.end(), e) == primary.end()) takes_.push_back({k, s, e});
    }
}

SynthTake SynthGenerator::generate(const TakeSpec& spec) const {
  if (spec.speaker < 0 || spec.speaker >= params_.speakers || spec.sentence < 0 ||
      spec.sentence >= params_.sentences)
    throw InvalidArgument("SynthGenerator::generate: take " + take_id(spec) + " is outside the corpus (" +
                          std::to_string(params_.speakers) + " speakers, " +
                          std::to_string(params_.sentences) + " sentences)");
  const auto seed = static_cast<std::uint64_t>(params_.seed);
  const double fps = params_.fps;
  const Sentence& sentence = sentences_[static_cast<std::size_t>(spec.sentence)];
  const std::vector<Segment>& segs = segments_[static_cast<std::size_t>(spec.sentence)];
  const FaceRig& rig = rigs_[static_cast<std::size_t>(spec.speaker)];
  const SpeakerStyle& style = rig.face().style;
  const Emotion emotion = spec.emotion;
  const EmotionProfile& profile = emotion_profile(emotion);
  const EmotionProfile& calm = emotion_profile(Emotion::Neutral);
  const double intensity = emotion == Emotion::Neutral ? 0.0 : params_.intensity;
  auto take_stream = [&](Purpose purpose) {
    return detail::stream(seed, purpose, static_cast<std::uint64_t>(spec.speaker),
                          static_cast<std::uint64_t>(spec.sentence), static_cast<std::uint64_t>(emotion));
  };

  SynthTake take;
  take.spec = spec;
  take.id = take_id(spec);
  take.text = sentence.text;
  take.intensity = intensity;

  // Timing: the neutral twin's durations, then this emotion's warp of them.
  VectorXd neutral = neutral_durations(segs, style, seed, spec.speaker, spec.sentence);
  fit_to_frames(neutral, fps);
  VectorXd durations = emotional_durations(segs, neutral, emotion, intensity, seed, spec.speaker, spec.sentence);
  fit_to_frames(durations, fps);
  const VectorXd bounds = segment_boundaries(durations);
  const VectorXd neutral_bounds = segment_boundaries(neutral);
  const Index frames = frame_count(bounds[bounds.size() - 1], fps);

  // Articulation, with the jaw amplitude growing with arousal.
  const MatrixXd articulation =
      articulation_curves(segs, durations, fps, frames, emotional_gain(emotion, intensity, style));

  // Expression (tonic and prosodic gestures, tied to this take's syllables) and the
  // spontaneous gestures, which nothing in the neutral twin predicts.
  auto tonic_rng = take_stream(Purpose::Tonic);
  auto prosody_rng = take_stream(Purpose::Prosody);
  Expression expressive = expression_controls(segs, bounds, frames, fps, emotion, intensity,
                                              style.expressivity, tonic_rng, prosody_rng);
  const MatrixXd& expression = expressive.controls;
  auto spontaneous_rng = take_stream(Purpose::Spontaneous);
  const double blink_rate =
      std::max(0.05, calm.blink_rate + (profile.blink_rate - calm.blink_rate) * intensity);
  const MatrixXd spontaneous =
      params_.spontaneous * spontaneous_controls(frames, fps, blink_rate, spontaneous_rng);

  const MatrixXd controls = combine_controls(articulation, expression + spontaneous);
  MatrixXd head_fixed = rig.deform(controls);
  // What a model could at best explain: the same take without the spontaneous part.
  MatrixXd unpredictable = head_fixed - rig.deform(combine_controls(articulation, expression));
  // Stable markers slide a little on the skin (a few tenths of a millimetre).
  {
    auto rng = take_stream(Purpose::SkinSlide);
    for (Index m : stable_markers())
      for (int a = 0; a < 3; ++a) {
        const VectorXd v = 0.25 * params_.spontaneous * Wiggle(rng, 0.1, 0.6).sample(frames, fps);
        head_fixed.col(m * 3 + a) += v;
        unpredictable.col(m * 3 + a) += v;
      }
  }

  auto head_rng = take_stream(Purpose::HeadMotion);
  const double head_scale = params_.head_motion * (1.0 + (profile.head_motion - 1.0) * intensity);
  HeadTrajectory pose = head_motion(frames, fps, head_scale, expressive.nods, head_rng);
  MatrixXd clean = apply_pose(head_fixed, pose);

  auto noise_rng = take_stream(Purpose::Noise);
  const MatrixXd noise = marker_noise(frames, clean.cols(), params_.noise_mm, noise_rng);
  const int dims = params_.dims;
  MotionClip& motion = take.motion;
  motion.dims = dims;
  motion.fps = fps;
  motion.marker_names = marker_names();
  motion.source = take.id;
  double floor_ms;
  if (dims == 3) {
    motion.data = clean + noise;
    floor_ms = (unpredictable.squaredNorm() + noise.squaredNorm()) / static_cast<double>(clean.size());
  } else {
    // The (x, y) projection of the world positions; the floor in the same coordinates.
    HeadTrajectory turn = pose;
    turn.translation.setZero();
    const MatrixXd unpredictable_world = apply_pose(unpredictable, turn);
    motion.data.resize(frames, kMarkerCount * 2);
    double sum = 0.0;
    for (Index m = 0; m < kMarkerCount; ++m) {
      motion.data.middleCols(m * 2, 2) = clean.middleCols(m * 3, 2) + noise.middleCols(m * 3, 2);
      sum += unpredictable_world.middleCols(m * 3, 2).squaredNorm() + noise.middleCols(m * 3, 2).squaredNorm();
    }
    floor_ms = sum / static_cast<double>(motion.data.size());
  }
  auto gap_rng = take_stream(Purpose::Gaps);
  add_gaps(motion.data, dims, fps, params_.gap_rate, gap_rng);
  if (params_.swaps) {
    auto swap_rng = take_stream(Purpose::Swaps);
    add_swaps(motion.data, dims, fps, swap_rng);
  }

  // Ground truth.
  SynthTruth& truth = take.truth;
  truth.head_pose = std::move(pose);
  make_intervals(segs, sentence, bounds, truth.phones, truth.words);
  truth.neutral_twin = take_id({spec.speaker, spec.sentence, Emotion::Neutral});
  truth.time_knots.resize(bounds.size(), 2);
  truth.time_knots.col(0) = bounds;
  truth.time_knots.col(1) = neutral_bounds;
  truth.time_map.resize(frames);
  for (Index f = 0; f < frames; ++f)
    truth.time_map[f] = interpolate(bounds, neutral_bounds, static_cast<double>(f) / fps);
  truth.noise_floor_mm = std::sqrt(floor_ms);
  truth.head_fixed = std::move(head_fixed);
  truth.clean = std::move(clean);
  truth.controls = controls;

  // Labels as a forced aligner writes them.
  auto aligner_rng = take_stream(Purpose::Aligner);
  const VectorXd aligned = aligner_boundaries(bounds, aligner_rng);
  std::vector<LabelInterval> phones, words;
  make_intervals(segs, sentence, aligned, phones, words);
  take.phones = {"phones", false, std::move(phones)};
  take.words = {"words", false, std::move(words)};
  return take;
}

SynthCorpus generate_corpus(const SynthParams& params) {
  const SynthGenerator generator(params);
  SynthCorpus corpus;
  corpus.params = generator.params();
  corpus.sentences = generator.sentences();
  const auto& specs = generator.takes();
  corpus.takes.resize(specs.size());
  parallel_for(0, static_cast<Index>(specs.size()), params.threads, [&](Index i) {
    corpus.takes[static_cast<std::size_t>(i)] = generator.generate(specs[static_cast<std::size_t>(i)]);
  });
  NoiseFloor floor;
  for (const SynthTake& t : corpus.takes) floor.add(t);
  corpus.noise_floor_mm = floor.value();
  return corpus;
}

void NoiseFloor::add(const SynthTake& take) {
  const double frames = static_cast<double>(take.motion.frames());
  const double ms = take.truth.noise_floor_mm * take.truth.noise_floor_mm * frames;
  all_sum_ += ms;
  all_frames_ += frames;
  if (take.spec.emotion != Emotion::Neutral) {
    emotional_sum_ += ms;
    emotional_frames_ += frames;
  }
}

void NoiseFloor::add_from(const NoiseFloor& other) {
  emotional_sum_ += other.emotional_sum_;
  emotional_frames_ += other.emotional_frames_;
  all_sum_ += other.all_sum_;
  all_frames_ += other.all_frames_;
}

double NoiseFloor::value() const {
  if (emotional_frames_ > 0) return std::sqrt(emotional_sum_ / emotional_frames_);
  return all_frames_ > 0 ? std::sqrt(all_sum_ / all_frames_) : 0.0;
}

}  // namespace fetrans::synth
