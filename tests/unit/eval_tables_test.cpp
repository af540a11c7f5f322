#include "fetrans/eval/tables.hpp"

#include <gtest/gtest.h>

namespace fetrans {
namespace {

// A hand-made result: two models, two splits, clean + one noise condition.
EvalResult small_result() {
  EvalResult r;
  r.models = {"lr", "iotrbm"};
  r.conditions = {{NoiseTarget::None, 0.0}, {NoiseTarget::Input, 1.0}};
  r.splits = {Split{{0, 1}, {2}}, Split{{1, 2}, {0}}};
  r.rms = {{{{7.0, 0.0, 1}, {7.2, 0.0, 1}}, {{5.9, 0.1, 3}, {6.1, 0.3, 3}}},
           {{{140.0, 0.0, 1}, {150.0, 0.0, 1}}, {{6.2, 0.0, 3}, {6.4, 0.0, 3}}}};
  r.fit_seconds = {0.5, 12.0};
  return r;
}

TEST(Tables, TableOneListsSplitsAndMeanStd) {
  const std::string md = table_one_markdown(small_result());
  EXPECT_EQ(md,
            "| model | split 1 | split 2 | mean ± std |\n"
            "|---|---:|---:|---:|\n"
            "| lr | 7.00 | 7.20 | 7.10 ± 0.14 |\n"
            "| iotrbm | 5.90 ± 0.10 | 6.10 ± 0.30 | 6.00 ± 0.14 |\n");
}

TEST(Tables, TableTwoHasOneColumnPerCondition) {
  const std::string md = table_two_markdown(small_result());
  EXPECT_NE(md.find("| model | clean | input σ=1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| lr | 7.10 ± 0.14 | 145.00 ± 7.07 |"), std::string::npos) << md;
  EvalResult clean_only = small_result();
  clean_only.conditions.resize(1);
  EXPECT_EQ(table_two_markdown(clean_only), "");
}

TEST(Tables, CsvHasOneRowPerCell) {
  const std::string csv = results_csv(small_result());
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2);
  EXPECT_NE(csv.find("1,input,1,lr,2,150,0,1\n"), std::string::npos) << csv;
}

TEST(Tables, JsonCarriesEverything) {
  const auto j = results_to_json(small_result());
  EXPECT_EQ(j["models"][1], "iotrbm");
  EXPECT_EQ(j["conditions"][1]["label"], "input σ=1");
  EXPECT_DOUBLE_EQ(j["rms"][0]["iotrbm"]["mean_mm"].get<double>(), 6.0);
  EXPECT_EQ(j["rms"][0]["iotrbm"]["splits"][0]["runs"], 3);
  EXPECT_DOUBLE_EQ(j["fit_seconds"]["iotrbm"].get<double>(), 12.0);
}

}  // namespace
}  // namespace fetrans
