// Damaged files: every reader either reads them or throws a fetrans error, never anything else
// (and, in the AddressSanitizer build, never reads out of bounds). Each case mutates a valid
// file at random positions, with seeds from test_seed().

#include <gtest/gtest.h>

#include <functional>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/c3d.hpp"
#include "fetrans/io/csv.hpp"
#include "fetrans/io/lab.hpp"
#include "fetrans/io/textgrid.hpp"
#include "fetrans/io/trc.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

constexpr int kCases = 150;

// `good` damaged by case k: a few bytes overwritten (biased to the start, where headers are), or
// the file cut short.
std::string damaged(const std::string& good, std::uint64_t k) {
  RandomStream rng(testing::test_seed(), {77, k});
  std::string bytes = good;
  if (rng() % 4 == 0) return bytes.substr(0, rng() % bytes.size());
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const std::size_t span = rng() % 2 ? std::min<std::size_t>(bytes.size(), 1200) : bytes.size();
    const std::size_t at = rng() % span;
    const char choices[] = {'\0', '\x7f', '\xff', '\x80', '0', '9', '-', '"', '\n', '\t', ',', '#', '<'};
    bytes[at] = rng() % 2 ? static_cast<char>(rng() & 0xff) : choices[rng() % sizeof choices];
  }
  return bytes;
}

void expect_only_fetrans_errors(const std::string& good, const std::function<void(const std::string&)>& read) {
  for (int k = 0; k < kCases; ++k) {
    const std::string bytes = damaged(good, static_cast<std::uint64_t>(k));
    try {
      read(bytes);
    } catch (const Error&) {
      // expected for most cases
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << k << ": not a fetrans error: " << e.what();
    }
  }
}

TEST(IoRobustness, DamagedC3dFiles) {
  C3dFile f;
  f.clip.marker_names = {"A", "B", "C"};
  f.clip.data.setConstant(12, 9, 25.0);
  f.parameters.set("ANALOG", C3dParameter::int16s("USED", {2}, true));
  f.analog.setConstant(12, 4, 1.0f);
  const auto path = (testing::fresh_temp_dir("robust-c3d") / "x.c3d").string();
  for (const auto storage : {C3dStorage::Float, C3dStorage::Integer}) {
    C3dWriteOptions options;
    options.storage = storage;
    const std::string good = encode_c3d(f, options);
    expect_only_fetrans_errors(good, [&](const std::string& bytes) {
      write_file_atomically(path, bytes);
      read_c3d_file(path);
    });
  }
}

TEST(IoRobustness, DamagedTextFiles) {
  const std::vector<LabelTier> tiers = {{"phones", false, {{0, 0.5, "a"}, {0.5, 1, "\"b\""}}},
                                        {"marks", true, {{0.2, 0.2, "m"}}}};
  expect_only_fetrans_errors(format_textgrid(tiers, 0, 1),
                             [](const std::string& b) { parse_textgrid(b, "x.TextGrid"); });
  expect_only_fetrans_errors("#\n0.1 125 a\n0.2 125 b\n", [](const std::string& b) { parse_lab(b, "x.lab"); });
  expect_only_fetrans_errors("0 1000 a\n1000 2000 b\n", [](const std::string& b) { parse_lab(b, "x.lab"); });
  MotionClip clip;
  clip.marker_names = {"A", "B"};
  clip.data.setConstant(4, 6, 1.5);
  expect_only_fetrans_errors(format_trc(clip, "x.trc"), [](const std::string& b) { parse_trc(b, "x.trc"); });
  expect_only_fetrans_errors(format_csv(clip), [](const std::string& b) { parse_csv(b, "x.csv"); });
}

}  // namespace
}  // namespace fetrans
