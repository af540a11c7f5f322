#pragma once
/// @file generator.hpp
/// The synthetic talking-face corpus generator: parameters, presets, and the takes it makes in
/// memory (motion, aligner-style labels, ground truth). Writing a corpus folder is in
/// synth/corpus_writer.hpp.

#include <cstdint>
#include <string>
#include <vector>

#include "fetrans/core/params.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/io/labels.hpp"
#include "fetrans/io/motion_clip.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/synth/controls.hpp"
#include "fetrans/synth/emotion.hpp"
#include "fetrans/synth/head_motion.hpp"
#include "fetrans/synth/phonetics.hpp"
#include "fetrans/synth/speech.hpp"

namespace fetrans::synth {

/// The generator's version: part of the cache key of the embedded default corpus. Bump it
/// whenever the output for a seed changes.
inline constexpr int kGeneratorVersion = 1;

/// What to generate. Presets (synth_preset) set the sizes; every field can be overridden.
struct SynthParams {
  int sentences;
  int speakers;
  std::string emotions;
  int extra_sentences;
  std::string extra_emotions;
  double intensity;
  double fps;
  int dims;
  std::int64_t seed;
  double noise_mm;
  double gap_rate;
  bool swaps;
  double head_motion;
  double spontaneous;
  MotionFormat format;
  int threads;

  FETRANS_PARAMS(SynthParams)
  template <class V>
  void visit(V&& v) {
    v(param("sentences", sentences, 200).min(1).max(100000)
          .help("number of sentences, each spoken in every emotion of `emotions`"));
    v(param("speakers", speakers, 1).min(1).max(1000).help("number of speakers (faces and styles)"));
    v(param("emotions", emotions, "neutral,happy")
          .help("comma-separated emotions spoken for every sentence (neutral, happy, sad, angry, "
                "fear, surprised, disgusted)"));
    v(param("extra_sentences", extra_sentences, 30).min(0).max(100000)
          .help("the first this many sentences are also spoken in `extra_emotions`"));
    v(param("extra_emotions", extra_emotions, "sad,angry,fear,surprised,disgusted")
          .help("comma-separated emotions spoken for the first `extra_sentences` sentences"));
    v(param("intensity", intensity, 1.0).above(0.0).max(2.0)
          .help("intensity of the emotions (1 = full, as acted)"));
    v(param("fps", fps, 100.0).min(10.0).max(1000.0).help("frame rate of the motion, frames per second"));
    v(param("dims", dims, 3).min(2).max(3)
          .help("3: marker positions in mm; 2: their (x, y) projection, 206 values a frame"));
    v(param("seed", seed, std::int64_t{1}).min(std::int64_t{0}).help("seed of every random choice"));
    v(param("noise_mm", noise_mm, 0.2).min(0.0).max(10.0).help("marker noise, sd per axis, mm"));
    v(param("gap_rate", gap_rate, 0.02).min(0.0).max(10.0)
          .help("occlusion dropouts per marker per second (6x on the inner lips, 2x on lips and lids)"));
    v(param("swaps", swaps, false).help("swap neighbouring inner-lip labels now and then"));
    v(param("head_motion", head_motion, 1.0).min(0.0).max(10.0)
          .help("scale of the random head motion (1: a few degrees, a few cm)"));
    v(param("spontaneous", spontaneous, 1.0).min(0.0).max(10.0)
          .help("scale of the spontaneous gestures (blinks, brow and mouth movements)"));
    v(param("format", format, MotionFormat::C3d)
          .choices({{"c3d", MotionFormat::C3d}, {"trc", MotionFormat::Trc}, {"csv", MotionFormat::Csv}})
          .help("file format of the motion files (2D takes: csv)"));
    v(param("threads", threads, 0).min(0).help("threads to generate with (0: all available)"));
  }
};

/// The presets' names: tiny, default, paper.
const std::vector<std::string>& synth_preset_names();

/// Parameters of a preset: `paper` = 539 sentences × 7 emotions; `default` = 200
/// neutral/happy pairs plus the other five emotions for 30 sentences; `tiny` = a handful of
/// takes for tests. InvalidArgument for another name.
SynthParams synth_preset(const std::string& name);

/// What one take is.
struct TakeSpec {
  int speaker = 0;
  int sentence = 0;
  Emotion emotion = Emotion::Neutral;
};

/// "spk0_sen007_happy".
std::string take_id(const TakeSpec& spec);

/// The ground truth of one take.
struct SynthTruth {
  HeadTrajectory head_pose;                   ///< world = R · head-fixed + T, per frame
  std::vector<LabelInterval> phones;    ///< true phone times ("" = silence), seconds
  std::vector<LabelInterval> words;     ///< true word times ("" = silence), seconds
  std::string neutral_twin;             ///< id of the neutral take of the same speaker and sentence (in the corpus when its emotions include neutral)
  VectorXd time_map;                    ///< #frames: the neutral twin's time (s) of each frame
  MatrixXd time_knots;                  ///< #boundaries × 2: (this take's time, twin's time), s
  double noise_floor_mm = 0.0;          ///< RMS (mm) of what no model can predict: noise, spontaneous gestures, skin slide
  MatrixXd head_fixed;                  ///< #frames × (#markers · 3): noise-free face, head frame
  MatrixXd clean;                       ///< #frames × (#markers · 3): noise-free world positions
  MatrixXd controls;                    ///< #frames × kControlCount: the activations the face got
};

/// One generated take.
struct SynthTake {
  TakeSpec spec;
  std::string id;
  std::string text;
  double intensity = 0.0;  ///< 0 for neutral takes
  MotionClip motion;       ///< what the capture delivers: noise, gaps, swaps; 3D or 2D
  LabelTier words;         ///< as a forced aligner writes them (boundary errors included)
  LabelTier phones;
  SynthTruth truth;
};

/// The generator: validated parameters, the sentences and the speakers' faces. generate() is
/// const and thread-safe; a take depends only on the seed and on what it is.
class SynthGenerator {
 public:
  explicit SynthGenerator(const SynthParams& params);

  const SynthParams& params() const { return params_; }
  const std::vector<Sentence>& sentences() const { return sentences_; }
  /// Every take of the corpus, in corpus order (speaker, sentence, emotion).
  const std::vector<TakeSpec>& takes() const { return takes_; }

  SynthTake generate(const TakeSpec& spec) const;

 private:
  SynthParams params_;
  std::vector<Sentence> sentences_;
  std::vector<std::vector<Segment>> segments_;
  std::vector<FaceRig> rigs_;
  std::vector<TakeSpec> takes_;
};

/// A corpus in memory.
struct SynthCorpus {
  SynthParams params;
  std::vector<Sentence> sentences;
  std::vector<SynthTake> takes;
  double noise_floor_mm = 0.0;  ///< over the emotional takes (all takes if none), see SynthTruth
};

/// Generates every take in memory, in parallel over takes (params.threads). For small corpora;
/// write_synth_corpus streams large ones to disk.
SynthCorpus generate_corpus(const SynthParams& params);

/// The corpus noise floor from per-take floors: the frame-weighted RMS over the emotional
/// takes (over all takes when there are none). Add the takes in any order.
class NoiseFloor {
 public:
  void add(const SynthTake& take);
  /// Adds what another accumulator has seen (for per-thread accumulators).
  void add_from(const NoiseFloor& other);
  double value() const;

 private:
  double emotional_sum_ = 0.0, emotional_frames_ = 0.0, all_sum_ = 0.0, all_frames_ = 0.0;
};

}  // namespace fetrans::synth
