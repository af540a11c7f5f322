#include "fetrans/io/corpus.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <unordered_set>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/motion_io.hpp"

namespace fetrans {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr const char* kManifest = "corpus.json";
constexpr const char* kMarkerSetFile = "markerset.json";
constexpr const char* kMarkerSetFormat = "fetrans-markerset";
constexpr int kMarkerSetVersion = 1;

// Typed access to a JSON document that reports the file and the key path of a bad value.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ParseError(file_, key + ": " + what);
  }

  const Json& field(const Json& object, const std::string& key, const std::string& path) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(path + key, "missing");
    return *it;
  }
  std::string string(const Json& object, const std::string& key, const std::string& path,
                     const char* fallback = nullptr) const {
    if (fallback && !object.contains(key)) return fallback;
    const Json& v = field(object, key, path);
    if (!v.is_string()) fail(path + key, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }
  double number(const Json& object, const std::string& key, const std::string& path,
                const double* fallback = nullptr) const {
    if (fallback && !object.contains(key)) return *fallback;
    const Json& v = field(object, key, path);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      fail(path + key, "expected a number, got " + v.dump());
    return v.get<double>();
  }
  int integer(const Json& object, const std::string& key, const std::string& path) const {
    const Json& v = field(object, key, path);
    if (!v.is_number_integer()) fail(path + key, "expected an integer, got " + v.dump());
    return v.get<int>();
  }
  std::vector<std::string> strings(const Json& object, const std::string& key,
                                   const std::string& path) const {
    const Json& v = field(object, key, path);
    if (!v.is_array()) fail(path + key, "expected an array of strings, got " + v.dump());
    std::vector<std::string> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string())
        fail(path + key + "[" + std::to_string(i) + "]", "expected a string, got " + v[i].dump());
      out.push_back(v[i].get<std::string>());
    }
    return out;
  }

  Json parse(const std::string& text) const {
    try {
      return Json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
      // Report the line of the byte nlohmann stopped at.
      const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
      const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
      std::string what = e.what();
      const auto colon = what.find("]: ");
      throw ParseError(file_, ParseError::Line{line},
                       "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 3)));
    }
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

void check_format(const Reader& r, const Json& j, const char* format, int supported) {
  if (!j.is_object()) r.fail("(top level)", "expected a JSON object");
  const std::string found = r.string(j, "format", "");
  if (found != format) r.fail("format", "expected \"" + std::string(format) + "\", got \"" + found + "\"");
  const int version = r.integer(j, "version", "");
  if (version < 1 || version > supported)
    r.fail("version", "file format version " + std::to_string(version) + " needs a newer fetrans (this one reads versions 1 to " +
                          std::to_string(supported) + ")");
}

// What is wrong with a marker set ("key: problem"), or "" when nothing is.
std::string marker_set_problem(const MarkerSet& set) {
  std::unordered_set<std::string> known;
  for (const auto& n : set.names)
    if (!known.insert(n).second) return "names: marker '" + n + "' appears twice";
  std::set<std::string> group_names;
  for (const auto& [group_name, members] : set.groups) {
    if (!group_names.insert(group_name).second) return "groups: group '" + group_name + "' appears twice";
    for (const auto& m : members)
      if (!known.count(m)) return "groups." + group_name + ": '" + m + "' is not a marker";
  }
  for (const auto& m : set.stabilisation)
    if (!known.count(m)) return "stabilisation: '" + m + "' is not a marker";
  return {};
}

MarkerSet load_marker_set(const std::string& path) {
  const Reader r(path);
  const Json j = r.parse(read_file(path));
  check_format(r, j, kMarkerSetFormat, kMarkerSetVersion);
  MarkerSet set;
  set.names = r.strings(j, "names", "");
  if (j.contains("groups")) {
    const Json& groups = j["groups"];
    if (!groups.is_object()) r.fail("groups", "expected an object of arrays, got " + groups.dump());
    for (auto it = groups.begin(); it != groups.end(); ++it)
      set.groups.emplace_back(it.key(), r.strings(groups, it.key(), "groups."));
  }
  if (j.contains("stabilisation")) set.stabilisation = r.strings(j, "stabilisation", "");
  const std::string problem = marker_set_problem(set);
  if (!problem.empty()) throw ParseError(path, problem);
  return set;
}

Take load_take(const Reader& r, const Json& j, std::size_t index) {
  const std::string path = "takes[" + std::to_string(index) + "].";
  if (!j.is_object()) r.fail("takes[" + std::to_string(index) + "]", "expected an object");
  Take t;
  const double one = 1.0;
  t.id = r.string(j, "id", path);
  t.speaker = r.string(j, "speaker", path);
  t.sentence_id = r.string(j, "sentence_id", path);
  t.sentence_text = r.string(j, "sentence_text", path, "");
  t.emotion = r.string(j, "emotion", path);
  t.intensity = r.number(j, "intensity", path, &one);
  t.motion_file = r.string(j, "motion_file", path);
  t.label_file = r.string(j, "label_file", path, "");
  t.ground_truth_file = r.string(j, "ground_truth_file", path, "");
  if (t.id.empty()) r.fail(path + "id", "must not be empty");
  if (t.motion_file.empty()) r.fail(path + "motion_file", "must not be empty");
  return t;
}

Corpus load_manifest(const std::string& dir) {
  const std::string path = (fs::path(dir) / kManifest).string();
  const Reader r(path);
  const Json j = r.parse(read_file(path));
  check_format(r, j, Corpus::kFormat, Corpus::kVersion);
  Corpus c;
  c.root = dir;
  c.version = j["version"].get<int>();
  c.fps = r.number(j, "fps", "");
  if (!(c.fps > 0)) r.fail("fps", "must be positive, got " + j["fps"].dump());
  c.units = r.string(j, "units", "", "mm");
  if (c.units != "mm") r.fail("units", "expected \"mm\" (motion files are read in mm), got \"" + c.units + "\"");
  c.dims = r.integer(j, "dims", "");
  if (c.dims != 2 && c.dims != 3) r.fail("dims", "expected 2 or 3, got " + std::to_string(c.dims));
  if (j.contains("metadata")) {
    if (!j["metadata"].is_object()) r.fail("metadata", "expected an object, got " + j["metadata"].dump());
    c.metadata = j["metadata"];
  }
  const Json& takes = r.field(j, "takes", "");
  if (!takes.is_array()) r.fail("takes", "expected an array of takes");
  std::map<std::string, std::size_t> ids;
  for (std::size_t i = 0; i < takes.size(); ++i) {
    c.takes.push_back(load_take(r, takes[i], i));
    const auto [it, inserted] = ids.emplace(c.takes.back().id, i);
    if (!inserted)
      r.fail("takes[" + std::to_string(i) + "].id",
             "'" + c.takes.back().id + "' is also the id of takes[" + std::to_string(it->second) + "]");
  }
  const std::string set_file = r.string(j, "marker_set", "", kMarkerSetFile);
  c.marker_set = load_marker_set(c.path_of(set_file));
  return c;
}

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

Corpus discover(const std::string& dir) {
  std::vector<fs::path> motion_files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = lower(entry.path().extension().string());
    if (ext == ".c3d" || ext == ".trc" || ext == ".csv") motion_files.push_back(entry.path());
  }
  if (ec) throw IoError(dir, "cannot list the folder: " + ec.message());
  std::sort(motion_files.begin(), motion_files.end());

  Corpus c;
  c.root = dir;
  c.metadata = Json::object();
  c.metadata["discovered"] = true;
  std::map<std::string, std::string> ids;  // id -> file, to report duplicates
  for (const auto& file : motion_files) {
    const std::string stem = file.stem().string();
    const auto last = stem.rfind('_');
    const auto middle = last == std::string::npos || last == 0 ? std::string::npos : stem.rfind('_', last - 1);
    if (middle == std::string::npos || middle == 0) continue;  // not {speaker}_{sentence}_{emotion}
    Take t;
    t.id = stem;
    t.speaker = stem.substr(0, middle);
    t.sentence_id = stem.substr(middle + 1, last - middle - 1);
    t.emotion = stem.substr(last + 1);
    if (t.sentence_id.empty() || t.emotion.empty()) continue;
    t.intensity = lower(t.emotion) == "neutral" ? 0.0 : 1.0;
    t.motion_file = file.filename().string();
    for (const char* ext : {".TextGrid", ".textgrid", ".lab"}) {
      const fs::path label = file.parent_path() / (stem + ext);
      if (fs::is_regular_file(label)) {
        t.label_file = label.filename().string();
        break;
      }
    }
    const auto [it, inserted] = ids.emplace(t.id, t.motion_file);
    if (!inserted)
      throw ParseError((fs::path(dir) / t.motion_file).string(),
                       "take '" + t.id + "' also has the motion file " + it->second);
    c.takes.push_back(std::move(t));
  }
  if (c.takes.empty())
    throw ParseError(dir, std::string("no ") + kManifest +
                              " and no motion files named {speaker}_{sentence}_{emotion}.c3d, .trc or .csv");
  const MotionClip first = read_motion(c.path_of(c.takes.front().motion_file));
  c.fps = first.fps;
  c.dims = first.dims;
  c.marker_set.names = first.marker_names;
  return c;
}

Json marker_set_json(const MarkerSet& set) {
  Json j;
  j["format"] = kMarkerSetFormat;
  j["version"] = kMarkerSetVersion;
  j["names"] = set.names;
  j["groups"] = Json::object();
  for (const auto& [name, members] : set.groups) j["groups"][name] = members;
  j["stabilisation"] = set.stabilisation;
  return j;
}

Json take_json(const Take& t) {
  Json j;
  j["id"] = t.id;
  j["speaker"] = t.speaker;
  j["sentence_id"] = t.sentence_id;
  j["sentence_text"] = t.sentence_text;
  j["emotion"] = t.emotion;
  j["intensity"] = t.intensity;
  j["motion_file"] = t.motion_file;
  j["label_file"] = t.label_file;
  j["ground_truth_file"] = t.ground_truth_file;
  return j;
}

}  // namespace

const std::vector<std::string>& MarkerSet::group(const std::string& name) const {
  for (const auto& [group_name, members] : groups)
    if (group_name == name) return members;
  std::string known;
  for (const auto& g : groups) known += (known.empty() ? "" : ", ") + g.first;
  throw InvalidArgument("marker set: no group '" + name + "' (groups: " + (known.empty() ? "none" : known) + ")");
}

void MarkerSet::validate(const std::string& where) const {
  const std::string problem = marker_set_problem(*this);
  if (!problem.empty()) throw InvalidArgument(where + ": " + problem);
}

std::string Corpus::path_of(const std::string& file) const {
  if (file.empty() || fs::path(file).is_absolute() || root.empty()) return file;
  return (fs::path(root) / file).string();
}

const Take& Corpus::take(const std::string& id) const {
  for (const auto& t : takes)
    if (t.id == id) return t;
  throw InvalidArgument("corpus " + root + ": no take '" + id + "'");
}

void save_corpus(const std::string& dir, const Corpus& corpus) {
  const std::string where = (fs::path(dir) / kManifest).string();
  if (!(corpus.fps > 0) || !std::isfinite(corpus.fps))
    throw InvalidArgument(where + ": fps must be positive");
  if (corpus.dims != 2 && corpus.dims != 3) throw InvalidArgument(where + ": dims must be 2 or 3");
  if (corpus.units != "mm") throw InvalidArgument(where + ": units must be mm");
  if (!corpus.metadata.is_object()) throw InvalidArgument(where + ": metadata must be a JSON object");
  corpus.marker_set.validate((fs::path(dir) / kMarkerSetFile).string());
  std::set<std::string> ids;
  for (std::size_t i = 0; i < corpus.takes.size(); ++i) {
    const Take& t = corpus.takes[i];
    const std::string at = where + ": takes[" + std::to_string(i) + "]";
    if (t.id.empty()) throw InvalidArgument(at + ".id must not be empty");
    if (t.motion_file.empty()) throw InvalidArgument(at + ".motion_file must not be empty");
    if (!std::isfinite(t.intensity)) throw InvalidArgument(at + ".intensity must be finite");
    if (!ids.insert(t.id).second) throw InvalidArgument(at + ".id '" + t.id + "' appears twice");
  }
  Json j;
  j["format"] = Corpus::kFormat;
  j["version"] = Corpus::kVersion;
  j["fps"] = corpus.fps;
  j["units"] = corpus.units;
  j["dims"] = corpus.dims;
  j["marker_set"] = kMarkerSetFile;
  j["metadata"] = corpus.metadata;
  j["takes"] = Json::array();
  for (const auto& t : corpus.takes) j["takes"].push_back(take_json(t));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir, "cannot create the folder: " + ec.message());
  write_file_atomically((fs::path(dir) / kMarkerSetFile).string(), marker_set_json(corpus.marker_set).dump(2) + "\n");
  write_file_atomically(where, j.dump(2) + "\n");
}

Corpus load_corpus(const std::string& dir) {
  if (!fs::is_directory(dir)) throw IoError(dir, "not a folder");
  if (fs::exists(fs::path(dir) / kManifest)) return load_manifest(dir);
  return discover(dir);
}

std::vector<TakePair> pairs(const Corpus& corpus, const std::string& from, const std::string& to) {
  // (speaker, sentence) -> the `to` takes in order, and how many have been used.
  std::map<std::pair<std::string, std::string>, std::vector<const Take*>> twins;
  for (const auto& t : corpus.takes)
    if (t.emotion == to) twins[{t.speaker, t.sentence_id}].push_back(&t);
  std::map<std::pair<std::string, std::string>, std::size_t> used;
  std::vector<TakePair> out;
  for (const auto& t : corpus.takes) {
    if (t.emotion != from) continue;
    const std::pair<std::string, std::string> key{t.speaker, t.sentence_id};
    const auto it = twins.find(key);
    if (it == twins.end()) continue;
    std::size_t& k = used[key];
    if (k < it->second.size()) out.push_back({t, *it->second[k++]});
  }
  return out;
}

}  // namespace fetrans
