#include "fetrans/report/evaluation_report.hpp"

#include <gtest/gtest.h>

#include "fetrans/io/atomic_file.hpp"
#include "test_support.hpp"

namespace fetrans {
namespace {

using testing::count_of;

// Two models, three splits, the clean condition and one noisy one; cell values encode where
// they are: 10·condition + model + split/10.
EvalResult small_result() {
  EvalResult result;
  result.models = {"lr", "zero<velocity>"};
  result.conditions = {NoiseCondition{}, NoiseCondition{NoiseTarget::Input, 0.1}};
  result.splits.resize(3);
  result.rms.assign(2, std::vector<std::vector<EvalCell>>(2, std::vector<EvalCell>(3)));
  for (std::size_t c = 0; c < 2; ++c)
    for (std::size_t m = 0; m < 2; ++m)
      for (std::size_t s = 0; s < 3; ++s)
        result.rms[c][m][s] = {10.0 * static_cast<double>(c) + static_cast<double>(m + 1) + 0.1 * static_cast<double>(s),
                               m == 1 ? 0.5 : 0.0, m == 1 ? 3 : 1};
  result.fit_seconds = {0.5, 0.0};
  return result;
}

TEST(EvaluationReport, HasBothTablesTheChartAndTheConfiguration) {
  const nlohmann::ordered_json config = {{"corpus", "/data/</x>"}, {"pair", {"neutral", "happy"}}};
  const std::string html = evaluation_report_html(small_result(), config, "eval & co");
  EXPECT_NE(html.find("<title>eval &amp; co</title>"), std::string::npos);
  // Table I: every split, and the mean ± sample std over splits (1.1 ± 0.1 for lr).
  const auto one = html.find("<table id=\"table-1\"");
  ASSERT_NE(one, std::string::npos);
  EXPECT_NE(html.find("<th>split 3</th>", one), std::string::npos);
  EXPECT_NE(html.find("<tr><th>lr</th><td>1.00</td><td>1.10</td><td>1.20</td><td>1.10 ± 0.10</td></tr>", one),
            std::string::npos);
  // A stochastic model's cells show their std over runs; names are escaped.
  EXPECT_NE(html.find("<tr><th>zero&lt;velocity&gt;</th><td>2.00 ± 0.50</td>", one), std::string::npos);
  // Table II: one column per condition.
  const auto two = html.find("<table id=\"table-2\"");
  ASSERT_NE(two, std::string::npos);
  EXPECT_NE(html.find("<th>input σ=0.1</th>", two), std::string::npos);
  EXPECT_NE(html.find("<td>11.10 ± 0.10</td>", two), std::string::npos);
  // The chart: one bar per model in each split and in the mean group.
  EXPECT_EQ(count_of(html, "<rect class=\"bar\""), 2u * 4u);
  EXPECT_NE(html.find("<title>lr, split 2: 1.10 ± 0.00 mm</title>"), std::string::npos);
  // The configuration, escaped, and all of it as data.
  EXPECT_NE(html.find("&quot;corpus&quot;: &quot;/data/&lt;/x&gt;&quot;"), std::string::npos);
  EXPECT_NE(html.find("\"config\":{\"corpus\":\"/data/<\\/x>\""), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
}

TEST(EvaluationReport, NoNoiseConditionsNoTableTwo) {
  EvalResult result = small_result();
  result.conditions.resize(1);
  result.rms.resize(1);
  const std::string html = evaluation_report_html(result, nlohmann::ordered_json::object());
  EXPECT_NE(html.find("table-1"), std::string::npos);
  EXPECT_EQ(html.find("table-2"), std::string::npos);
}

TEST(EvaluationReport, RefusesAResultWithoutCells) {
  EXPECT_EQ(testing::error_of<InvalidArgument>([] { evaluation_report_html(EvalResult(), {}); }),
            "evaluation_report_html: the result has 0 conditions, 0 tables of cells and 0 models; "
            "expected a result of evaluate()");
}

TEST(EvaluationReport, WritesTheFileAtomically) {
  const auto dir = testing::fresh_temp_dir("report-evaluation");
  const std::string path = (dir / "eval.html").string();
  write_evaluation_report(path, small_result(), {{"seed", 1}});
  EXPECT_EQ(read_file(path), evaluation_report_html(small_result(), {{"seed", 1}}));
}

}  // namespace
}  // namespace fetrans
