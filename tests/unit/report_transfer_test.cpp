#include "fetrans/report/transfer_report.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fetrans/io/atomic_file.hpp"
#include "fetrans/io/corpus.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/transfer/truth.hpp"
#include "eigen_near.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::count_of;

// The JSON the page carries, read back as the page's script reads it.
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"fetrans-data\">";
  const auto begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const auto end = html.find("</script>", begin);
  std::string json = html.substr(begin + open.size(), end - begin - open.size());
  // "<\/" is how JSON may spell "</"; nlohmann reads "\/" as "/".
  return nlohmann::json::parse(json);
}

// A clip's values as the page decodes them: origin[column] + quantum · k for each
// little-endian int16 k of the base64 text, NaN for k = −32768.
std::vector<double> clip_values(const nlohmann::json& clip) {
  const auto& v = clip["values"];
  EXPECT_EQ(v["encoding"], "int16-base64");
  const std::string text = v["data"];
  std::vector<unsigned char> bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    buffer = (buffer << 6) | static_cast<unsigned>(std::strchr(alphabet, c) - alphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((buffer >> bits) & 0xffu));
    }
  }
  const std::vector<double> origin = v["origin"];
  const double quantum = v["quantum"];
  std::vector<double> values;
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    const auto k = static_cast<std::int16_t>(static_cast<std::uint16_t>(bytes[i] | (bytes[i + 1] << 8)));
    values.push_back(k == -32768 ? NAN : origin[(i / 2) % origin.size()] + quantum * k);
  }
  return values;
}

// 20 frames of 4 3D markers moving slowly; the output is the input moved by (3, 4, 0) mm.
TransferReportData small_report() {
  TransferReportData data;
  data.input.dims = 3;
  data.input.fps = 50.0;
  data.input.marker_names = {"Subject:a", "b", "c", "d"};
  data.input.data.resize(20, 12);
  for (Index t = 0; t < 20; ++t)
    for (Index c = 0; c < 12; ++c) data.input.data(t, c) = 10.0 * static_cast<double>(c) + 0.1 * static_cast<double>(t);
  data.output = data.input;
  data.output.marker_names[0] = "a";
  for (Index m = 0; m < 4; ++m) {
    data.output.data.col(3 * m).array() += 3.0;
    data.output.data.col(3 * m + 1).array() += 4.0;
  }
  data.truth = data.input;
  data.labels = PhonemeTrack{{{0.0, 0.1, "HH"}, {0.1, 0.4, "AY"}}, "test labels"};
  data.from = "neutral";
  data.to = "happy";
  data.title = "a test <report>";
  data.details["model"] = "lr";
  return data;
}

TEST(TransferReport, FrameRmsErrorKnownAnswer) {
  MatrixXd a = MatrixXd::Zero(3, 6), b = MatrixXd::Zero(3, 6);
  b(0, 0) = 3.0;
  b(0, 1) = 4.0;  // marker 0 of frame 0 is 5 mm off, marker 1 is exact
  b(1, 3) = NAN;  // a gap: frame 1 has marker 0 only
  a(1, 0) = 2.0;
  a(2, 0) = NAN;
  a(2, 3) = NAN;  // no marker left in frame 2
  const VectorXd rms = frame_rms_error(a, b, 3);
  ASSERT_EQ(rms.size(), 3);
  EXPECT_DOUBLE_EQ(rms(0), std::sqrt(25.0 / 2.0));
  EXPECT_DOUBLE_EQ(rms(1), 2.0);
  EXPECT_TRUE(std::isnan(rms(2)));
  EXPECT_EQ(testing::error_of<ShapeError>([&] { frame_rms_error(a, b.leftCols(3), 3); }),
            "frame_rms_error: the clips are 3x6 and 3x3 with 3D markers");
}

TEST(TransferReport, PageCarriesEveryClipFrameByFrame) {
  const TransferReportData data = small_report();
  const std::string html = transfer_report_html(data);
  const nlohmann::json j = page_data(html);
  EXPECT_EQ(j["format"], "fetrans-report");
  EXPECT_EQ(j["kind"], "transfer");
  EXPECT_EQ(j["frames"], 20);
  EXPECT_EQ(j["dims"], 3);
  EXPECT_EQ(j["markers"].size(), 4u);
  ASSERT_EQ(j["clips"].size(), 3u);
  EXPECT_EQ(j["clips"][0]["role"], "input");
  EXPECT_EQ(j["clips"][1]["name"], "generated happy");
  EXPECT_EQ(j["clips"][2]["role"], "truth");
  for (const auto& clip : j["clips"]) EXPECT_EQ(clip_values(clip).size(), 20u * 4u * 3u);
  // Row-major: frame 1, marker 0, y is column 1 of row 1. The quantum here is 0.01 mm (the
  // clips move less than 327 mm), so a value is off by at most 0.005 mm.
  EXPECT_DOUBLE_EQ(j["clips"][0]["values"]["quantum"].get<double>(), 0.01);
  EXPECT_NEAR(clip_values(j["clips"][0])[12 + 1], 10.1, 0.005);
  EXPECT_NEAR(clip_values(j["clips"][1])[12 + 1], 14.1, 0.005);
  const std::vector<double> input = clip_values(j["clips"][0]);
  for (Index t = 0; t < 20; ++t)
    for (Index c = 0; c < 12; ++c) EXPECT_NEAR(input[static_cast<std::size_t>(t * 12 + c)], data.input.data(t, c), 0.005);
  ASSERT_EQ(j["error"].size(), 20u);
  for (const auto& e : j["error"]) EXPECT_DOUBLE_EQ(e.get<double>(), 5.0);  // |(3, 4, 0)|
  EXPECT_DOUBLE_EQ(j["error_rms_mm"].get<double>(), 5.0);
  EXPECT_EQ(j["labels"].size(), 2u);
  EXPECT_EQ(j["labels"][1]["label"], "AY");
  EXPECT_FALSE(j["links"].empty());
  EXPECT_EQ(j["views"].size(), 2u);
  EXPECT_EQ(j["details"]["model"], "lr");
  // Self-contained: no external script, style or any address.
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("<title>a test &lt;report&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"views\""), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"curve\""), std::string::npos);
  EXPECT_NE(html.find("max=\"19\""), std::string::npos);  // the scrubber covers every frame
}

TEST(TransferReport, TextInTheDataCannotCloseItsScript) {
  TransferReportData data = small_report();
  data.labels->intervals[0].label = "</script><script>alert(1)</script>";
  const std::string html = transfer_report_html(data);
  EXPECT_EQ(page_data(html)["labels"][0]["label"], "</script><script>alert(1)</script>");
  // The error trap, the data, the player: three scripts, three ends.
  EXPECT_EQ(count_of(html, "</script>"), 3u);
}

TEST(TransferReport, WithoutTruthTheCurveIsTheTransfersDisplacement) {
  TransferReportData data = small_report();
  data.truth.reset();
  data.labels.reset();
  const nlohmann::json j = page_data(transfer_report_html(data));
  EXPECT_EQ(j["clips"].size(), 2u);
  EXPECT_EQ(j["error_label"], "RMS difference, generated happy vs neutral input (mm)");
  EXPECT_DOUBLE_EQ(j["error"][7].get<double>(), 5.0);
  EXPECT_TRUE(j["labels"].empty());
  EXPECT_DOUBLE_EQ(data.overall_error(), 5.0);
}

TEST(TransferReport, TwoDimensionalTakesHaveOnlyTheFrontView) {
  TransferReportData data = small_report();
  for (MotionClip* clip : {&data.input, &data.output, &*data.truth}) {
    clip->dims = 2;
    clip->data.conservativeResize(Eigen::NoChange, 8);
  }
  const nlohmann::json j = page_data(transfer_report_html(data));
  EXPECT_EQ(j["dims"], 2);
  ASSERT_EQ(j["views"].size(), 1u);
  EXPECT_EQ(j["views"][0]["name"], "front");
  EXPECT_EQ(clip_values(j["clips"][0]).size(), 20u * 4u * 2u);
}

TEST(TransferReport, GapsStayGaps) {
  TransferReportData data = small_report();
  data.truth->data.block(3, 0, 1, 3).setConstant(NAN);
  const nlohmann::json j = page_data(transfer_report_html(data));
  EXPECT_TRUE(std::isnan(clip_values(j["clips"][2])[3 * 12]));
  EXPECT_DOUBLE_EQ(j["error"][3].get<double>(), 5.0);  // the other three markers
}

TEST(TransferReport, AnOutputFarOffCoarsensItsQuantumInsteadOfClipping) {
  TransferReportData data = small_report();
  data.output.data(5, 4) = 1e5;  // a diverged model: 100 m away
  const nlohmann::json j = page_data(transfer_report_html(data));
  const double quantum = j["clips"][1]["values"]["quantum"];
  EXPECT_GT(quantum, 1.0);  // about 95 m (the value minus its column's mean) over 32767 steps
  EXPECT_NEAR(clip_values(j["clips"][1])[5 * 12 + 4], 1e5, quantum / 2);  // half a quantum of rounding
  EXPECT_DOUBLE_EQ(j["clips"][0]["values"]["quantum"].get<double>(), 0.01);  // the others keep theirs
}

TEST(TransferReport, RefusesClipsThatDoNotMatchTheInput) {
  TransferReportData data = small_report();
  data.truth->data.conservativeResize(19, Eigen::NoChange);
  EXPECT_EQ(testing::error_of<ShapeError>([&] { transfer_report_html(data); }),
            "TransferReportData: the truth has 19 frames of 4 3D markers; the input has 20 of 4 3D");
  data = small_report();
  data.output.marker_names[2] = "z";
  EXPECT_EQ(testing::error_of<ShapeError>([&] { transfer_report_html(data); }),
            "TransferReportData: marker 2 of the output is 'z'; the input's is 'c'");
}

TEST(TransferReport, WritesTheFileAtomically) {
  const auto dir = testing::fresh_temp_dir("report-transfer");
  const TransferReportData data = small_report();
  const std::string path = (dir / "report.html").string();
  write_transfer_report(path, data);
  EXPECT_EQ(read_file(path), transfer_report_html(data));
  EXPECT_THROW(write_transfer_report((dir / "no" / "such" / "report.html").string(), data), IoError);
}

// A real transfer: an LR model trained on the tiny corpus, the report of one of its neutral
// takes with its happy twin as the truth, aligned by the labels.
TEST(TransferReport, PreparedFromAModelWithTruthAlignedByLabels) {
  const Corpus corpus = load_corpus(testing::fixture_path("synth/tiny").string());
  PipelineParams pipeline;
  pipeline.pca.n_components = 6;
  const PreparedPairs prepared = prepare_pairs(corpus, "neutral", "happy", pipeline, AlignParams());
  const TransferModel model = TransferModel::train(prepared, "lr", ModelChoice(), "neutral", "happy");
  const auto pair = pairs(corpus, "neutral", "happy")[0];
  const MotionClip neutral = read_motion(corpus.path_of(pair.from.motion_file));
  const MotionClip happy = read_motion(corpus.path_of(pair.to.motion_file));
  const PhonemeTrack neutral_labels = read_phones(corpus.path_of(pair.from.label_file));
  const PhonemeTrack happy_labels = read_phones(corpus.path_of(pair.to.label_file));

  const TransferReportData data = prepare_transfer_report(model, neutral, neutral_labels, happy, happy_labels);
  EXPECT_EQ(data.input.frames(), neutral.frames());
  EXPECT_EQ(data.output.frames(), neutral.frames());
  ASSERT_TRUE(data.truth.has_value());
  EXPECT_EQ(data.truth->frames(), neutral.frames());
  EXPECT_EQ(data.details["truth alignment"], "labels");
  // The report's truth is the training pair's truth: same stabilisation, same alignment.
  EXPECT_EIGEN_NEAR(data.truth->data, prepared.pairs[0].emotional.data, 1e-9);  // same arithmetic
  EXPECT_EIGEN_NEAR(data.input.data, prepared.pairs[0].neutral.data, 1e-9);
  // An LR model fitted on this pair reproduces it to within a few mm, far from its 0 or ∞.
  const double error = data.overall_error();
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 10.0);
  // The same number as fetrans transfer --truth (compare_with_truth) gives.
  EXPECT_DOUBLE_EQ(error, compare_with_truth(model, model.transfer_head_fixed(neutral), happy, &neutral_labels,
                                             &happy_labels).rms_mm);

  // Without the truth's labels the truth is aligned by DTW and still covers every frame.
  const TransferReportData by_dtw = prepare_transfer_report(model, neutral, neutral_labels, happy);
  EXPECT_EQ(by_dtw.details["truth alignment"], "dtw (no labels for both takes)");
  EXPECT_EQ(by_dtw.truth->frames(), neutral.frames());

  const nlohmann::json j = page_data(transfer_report_html(data));
  EXPECT_EQ(clip_values(j["clips"][0]).size(), static_cast<std::size_t>(neutral.data.size()));
  EXPECT_EQ(j["labels"].size(), neutral_labels.intervals.size());
}

}  // namespace
}  // namespace fetrans
