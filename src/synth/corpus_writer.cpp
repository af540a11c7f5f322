#include "fetrans/synth/corpus_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <unistd.h>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/version.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/io/trc.hpp"
#include "fetrans/io/textgrid.hpp"

namespace fetrans::synth {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const char* extension(MotionFormat f) {
  switch (f) {
    case MotionFormat::C3d: return ".c3d";
    case MotionFormat::Trc: return ".trc";
    case MotionFormat::Csv: return ".csv";
  }
  return ".c3d";
}

Json rows(const MatrixXd& m) {
  Json out = Json::array();
  for (Index r = 0; r < m.rows(); ++r) {
    Json row = Json::array();
    for (Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

Json intervals(const std::vector<LabelInterval>& list) {
  Json out = Json::array();
  for (const auto& i : list) out.push_back({{"start", i.start}, {"end", i.end}, {"label", i.label}});
  return out;
}

// Refuses a folder that holds anything but a corpus.
void check_target(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw IoError(dir, "exists and is not a folder; refusing to write a corpus there");
  if (fs::exists(fs::path(dir) / "corpus.json", ec)) return;
  if (fs::directory_iterator(dir, ec) != fs::directory_iterator())
    throw IoError(dir, "is not empty and holds no corpus.json; refusing to write a corpus into it "
                       "(choose a new or empty folder)");
}

// Plain write: the corpus folder as a whole is made atomic by its rename.
void write_plain(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw IoError(path.string(), "cannot write the file");
}

std::string sentence_id(int sentence) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%03d", sentence);
  return buffer;
}

}  // namespace

MarkerSet synth_marker_set() {
  MarkerSet set;
  set.names = marker_names();
  std::vector<std::string> stable;
  for (Index m : stable_markers()) stable.push_back(set.names[static_cast<std::size_t>(m)]);
  set.groups.emplace_back("stable", stable);
  for (const MarkerInfo& m : marker_set()) {
    auto it = std::find_if(set.groups.begin(), set.groups.end(),
                           [&](const auto& g) { return g.first == m.group; });
    if (it == set.groups.end()) set.groups.emplace_back(m.group, std::vector<std::string>{m.name});
    else it->second.push_back(m.name);
  }
  set.stabilisation = stable;
  return set;
}

Json truth_to_json(const SynthTake& take) {
  const SynthTruth& t = take.truth;
  Json j;
  j["format"] = "fetrans-synth-truth";
  j["version"] = 1;
  j["take"] = take.id;
  j["neutral_twin"] = t.neutral_twin;
  j["fps"] = take.motion.fps;
  j["frames"] = take.motion.frames();
  j["noise_floor_mm"] = t.noise_floor_mm;
  j["head_pose"] = {{"convention", "world = R * head + T; R from the unit quaternion (w, x, y, z); T in mm"},
                    {"rotation_wxyz", rows(t.head_pose.rotation)},
                    {"translation_mm", rows(t.head_pose.translation)}};
  j["phones"] = intervals(t.phones);
  j["words"] = intervals(t.words);
  Json map;
  map["knots"] = rows(t.time_knots);
  map["neutral_time_s"] = Json::array();
  for (Index f = 0; f < t.time_map.size(); ++f) map["neutral_time_s"].push_back(t.time_map[f]);
  j["time_map"] = std::move(map);
  return j;
}

Corpus write_synth_corpus(const std::string& dir, const SynthParams& params, const SynthProgress& progress) {
  if (params.dims == 2 && params.format != MotionFormat::Csv)
    throw InvalidArgument("SynthParams: dims 2 takes are written as CSV (C3D and TRC hold 3D "
                          "points); set format to csv");
  check_target(dir);
  const SynthGenerator generator(params);
  const auto& specs = generator.takes();
  const Index total = static_cast<Index>(specs.size());

  // Everything goes to a temporary folder beside `dir`, renamed into place at the end: an
  // interrupted run leaves no half corpus, and the files need no flush one by one.
  fs::path target = fs::absolute(fs::path(dir)).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "out/" or "."
  const fs::path parent = target.parent_path();
  const std::string stem = target.filename().string();
  const fs::path temp = parent / ("." + stem + ".tmp-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(temp, ec);
  fs::create_directories(temp / "truth", ec);
  if (ec) throw IoError(temp.string(), "cannot create the folder: " + ec.message());

  Corpus corpus;
  corpus.fps = params.fps;
  corpus.dims = params.dims;
  corpus.marker_set = synth_marker_set();
  corpus.root = dir;
  corpus.takes.resize(specs.size());
  C3dWriteOptions c3d;
  c3d.storage = C3dStorage::Integer;  // 0.01 mm resolution or better, half the size of float
  std::vector<NoiseFloor> floors(specs.size());
  std::mutex progress_mutex;
  Index done = 0;
  try {
    parallel_for(0, total, params.threads, [&](Index i) {
      const SynthTake take = generator.generate(specs[static_cast<std::size_t>(i)]);
      Take& entry = corpus.takes[static_cast<std::size_t>(i)];
      entry.id = take.id;
      entry.speaker = "spk" + std::to_string(take.spec.speaker);
      entry.sentence_id = sentence_id(take.spec.sentence);
      entry.sentence_text = take.text;
      entry.emotion = emotion_name(take.spec.emotion);
      entry.intensity = take.intensity;
      entry.motion_file = take.id + extension(params.format);
      entry.label_file = take.id + ".TextGrid";
      entry.ground_truth_file = "truth/" + take.id + ".json";
      std::string motion;
      switch (params.format) {
        case MotionFormat::C3d: {
          C3dFile file;
          file.clip = take.motion;
          motion = encode_c3d(file, c3d);
          break;
        }
        case MotionFormat::Trc: motion = format_trc(take.motion, entry.motion_file); break;
        case MotionFormat::Csv: motion = format_csv(take.motion); break;
      }
      write_plain(temp / entry.motion_file, motion);
      write_plain(temp / entry.label_file,
                  format_textgrid({take.words, take.phones}, 0.0,
                                  static_cast<double>(take.motion.frames()) / take.motion.fps));
      write_plain(temp / entry.ground_truth_file, truth_to_json(take).dump() + "\n");
      floors[static_cast<std::size_t>(i)].add(take);
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(++done, total);
      }
    });
    NoiseFloor floor;
    for (const NoiseFloor& f : floors) floor.add_from(f);

    Json meta;
    meta["generator"] = "fetrans synth";
    meta["generator_version"] = kGeneratorVersion;
    meta["library_version"] = version();
    meta["params"] = params_to_json(params);
    meta["noise_floor_mm"] = floor.value();
    meta["noise_floor"] =
        "RMS (mm, over the emotional takes' frames and coordinates) of what no model can predict "
        "from the neutral twin: marker noise, spontaneous gestures (blinks, brief expressions, "
        "slow drift) and the skin slide of the stable markers. A lower bound: the random choice "
        "of prosodic gestures and the tonic expression's slow fluctuation are not included.";
    meta["sentences"] = params.sentences;
    corpus.metadata = std::move(meta);
    save_corpus(temp.string(), corpus);

    // Swap the new corpus in; a corpus that was there goes only once the new one is in place.
    const fs::path old = parent / ("." + stem + ".old-" + std::to_string(::getpid()));
    const bool existed = fs::exists(target);
    if (existed) {
      fs::rename(target, old, ec);
      if (ec) throw IoError(dir, "cannot move the previous corpus aside: " + ec.message());
    }
    fs::rename(temp, target, ec);
    if (ec) {
      if (existed) fs::rename(old, target);
      throw IoError(dir, "cannot move the generated corpus into place: " + ec.message());
    }
    if (existed) fs::remove_all(old, ec);
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  return corpus;
}

std::string default_corpus_dir(std::int64_t seed, std::ostream* log) {
  fs::path cache;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) cache = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home) cache = fs::path(home) / ".cache";
  else throw IoError("$HOME", "neither XDG_CACHE_HOME nor HOME is set: no cache folder for the default corpus");
  const fs::path dir = cache / "fetrans" /
                       ("corpus-v" + std::to_string(kGeneratorVersion) + "-" + std::to_string(seed));
  std::error_code ec;
  if (fs::exists(dir / "corpus.json", ec)) {
    if (log) *log << "fetrans: using the default synthetic corpus in " << dir.string() << "\n";
    return dir.string();
  }
  if (log) *log << "fetrans: generating the default synthetic corpus into " << dir.string() << " (once)\n";
  SynthParams params = synth_preset("default");
  params.seed = seed;
  write_synth_corpus(dir.string(), params);
  return dir.string();
}

}  // namespace fetrans::synth
