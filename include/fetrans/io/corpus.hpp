#pragma once
/// @file corpus.hpp
/// A corpus of takes: the manifest (corpus.json) and the marker set (markerset.json) described
/// in docs/CORPUS.md, discovery of a folder of takes without a manifest, and pairing of takes
/// of the same speaker and sentence across emotions.
///
/// corpus.json:
/// @code
///   {"format": "fetrans-corpus", "version": 1, "fps": 100, "units": "mm", "dims": 3,
///    "marker_set": "markerset.json", "metadata": {...},
///    "takes": [{"id": "s01_003_happy", "speaker": "s01", "sentence_id": "003",
///               "sentence_text": "...", "emotion": "happy", "intensity": 1.0,
///               "motion_file": "s01_003_happy.c3d", "label_file": "s01_003_happy.TextGrid",
///               "ground_truth_file": "truth/s01_003_happy.json"}, ...]}
/// @endcode
/// markerset.json:
/// @code
///   {"format": "fetrans-markerset", "version": 1, "names": ["ForeheadL", ...],
///    "groups": {"stable": [...], "forehead": [...], "lips": [...]},
///    "stabilisation": ["ForeheadL", ...]}
/// @endcode
/// File names in takes are relative to the corpus folder (or absolute).

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace fetrans {

/// One take of a corpus.
struct Take {
  std::string id;  ///< unique within the corpus
  std::string speaker;
  std::string sentence_id;
  std::string sentence_text;
  std::string emotion;     ///< "neutral", "happy", ...
  double intensity = 1.0;  ///< of the emotion, 0 for neutral
  std::string motion_file;        ///< .c3d, .trc or .csv
  std::string label_file;         ///< .TextGrid or .lab; empty when none
  std::string ground_truth_file;  ///< the generator's truth (JSON); empty for real corpora
};

/// The markers of a corpus in file order, their named groups, and the stabilisation set.
struct MarkerSet {
  std::vector<std::string> names;
  /// Named groups (stable, forehead, skull, nose_bridge, lips, ...) in the order given; each
  /// member is one of names.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  std::vector<std::string> stabilisation;  ///< the markers stabilisation fits; each in names

  /// The members of group `name`; throws InvalidArgument listing the groups when absent.
  const std::vector<std::string>& group(const std::string& name) const;
  /// Throws InvalidArgument for duplicate names, or group or stabilisation members that are not
  /// markers; `where` prefixes the message.
  void validate(const std::string& where) const;
};

/// A corpus: its manifest, marker set and folder.
struct Corpus {
  static constexpr const char* kFormat = "fetrans-corpus";
  static constexpr int kVersion = 1;

  std::string format = kFormat;
  int version = kVersion;
  double fps = 100.0;
  std::string units = "mm";
  int dims = 3;
  MarkerSet marker_set;
  std::vector<Take> takes;
  /// Free facts about the corpus (the generator's seed, preset, noise floor, ...).
  nlohmann::ordered_json metadata = nlohmann::ordered_json::object();
  std::string root;  ///< the folder the file names are relative to (set by load_corpus)

  /// `file` made absolute against root (unchanged when already absolute or empty).
  std::string path_of(const std::string& file) const;
  /// The take with this id; throws InvalidArgument naming it when absent.
  const Take& take(const std::string& id) const;
};

/// Writes dir/corpus.json and dir/markerset.json atomically (creating dir when needed). Throws
/// InvalidArgument for an inconsistent corpus (duplicate take ids, empty ids or motion files,
/// a bad marker set, dims not 2 or 3, fps not positive), IoError when it cannot write.
void save_corpus(const std::string& dir, const Corpus& corpus);

/// Reads dir/corpus.json and the marker set it names. Without a manifest, discovers the takes
/// of dir named `{speaker}_{sentence}_{emotion}.{c3d,trc,csv}` (the speaker may contain '_';
/// the sentence and emotion may not) with `{same stem}.TextGrid` or `.lab` beside each as its
/// label file, in name order; fps, dims and marker names then come from the first take's
/// motion file, and metadata holds {"discovered": true}. Throws ParseError naming the file and
/// the key (e.g. "corpus.json: takes[2].emotion: expected a string") for a bad manifest, and
/// for a folder with neither a manifest nor takes.
Corpus load_corpus(const std::string& dir);

/// A take and its twin in another emotion (same speaker and sentence).
struct TakePair {
  Take from;
  Take to;
};

/// Takes of emotion `from` paired with the take of emotion `to` of the same speaker and
/// sentence, in the order of the `from` takes. Repeated takes pair in order (the k-th `from`
/// take of a sentence with its k-th `to` take); takes without a twin are left out.
std::vector<TakePair> pairs(const Corpus& corpus, const std::string& from, const std::string& to);

}  // namespace fetrans
