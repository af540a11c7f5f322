#include "fetrans/report/evaluation_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fetrans/eval/tables.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "html.hpp"

namespace fetrans {

using report_detail::append_escaped;

namespace {

std::string fixed(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// Eight colours that stay apart for colour-blind readers (Okabe and Ito).
const char* const kColours[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7",
                                "#56b4e9", "#d55e00", "#f0e442", "#000000"};

void append_table_one(std::string& out, const EvalResult& result) {
  out += "<table id=\"table-1\" class=\"results\"><thead><tr><th>model</th>";
  for (std::size_t s = 0; s < result.splits.size(); ++s) out += "<th>split " + std::to_string(s + 1) + "</th>";
  out += "<th>mean ± std</th></tr></thead><tbody>";
  for (std::size_t m = 0; m < result.models.size(); ++m) {
    out += "<tr><th>";
    append_escaped(out, result.models[m]);
    out += "</th>";
    for (const auto& cell : result.rms[0][m])
      out += "<td>" + fixed(cell.mean) + (cell.runs > 1 ? " ± " + fixed(cell.std) : std::string()) + "</td>";
    const EvalCell summary = result.over_splits(0, m);
    out += "<td>" + fixed(summary.mean) + " ± " + fixed(summary.std) + "</td></tr>";
  }
  out += "</tbody></table>\n";
}

void append_table_two(std::string& out, const EvalResult& result) {
  out += "<table id=\"table-2\" class=\"results\"><thead><tr><th>model</th>";
  for (const auto& condition : result.conditions) {
    out += "<th>";
    append_escaped(out, condition.label());
    out += "</th>";
  }
  out += "</tr></thead><tbody>";
  for (std::size_t m = 0; m < result.models.size(); ++m) {
    out += "<tr><th>";
    append_escaped(out, result.models[m]);
    out += "</th>";
    for (std::size_t c = 0; c < result.conditions.size(); ++c) {
      const EvalCell cell = result.over_splits(c, m);
      out += "<td>" + fixed(cell.mean) + " ± " + fixed(cell.std) + "</td>";
    }
    out += "</tr>";
  }
  out += "</tbody></table>\n";
}

// A step of 1, 2 or 5 × 10^k giving about five ticks up to `top`.
double tick_step(double top) {
  const double rough = top / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  for (const double factor : {1.0, 2.0, 5.0})
    if (factor * power >= rough) return factor * power;
  return 10.0 * power;
}

// Grouped bars of the clean RMS error: one group per split and one for the mean over splits,
// one bar per model, with ± std whiskers.
void append_bar_chart(std::string& out, const EvalResult& result) {
  const std::size_t models = result.models.size(), groups = result.splits.size() + 1;
  auto cell = [&](std::size_t g, std::size_t m) {
    return g + 1 < groups ? result.rms[0][m][g] : result.over_splits(0, m);
  };
  double top = 0.0;
  for (std::size_t g = 0; g < groups; ++g)
    for (std::size_t m = 0; m < models; ++m) {
      const EvalCell c = cell(g, m);
      if (std::isfinite(c.mean + c.std)) top = std::max(top, c.mean + c.std);
    }
  if (!(top > 0.0)) top = 1.0;
  const double step = tick_step(top);
  top = std::ceil(top / step) * step;

  const double left = 56, right = 16, upper = 16, bottom = 44, plot_height = 260;
  // Bars wide enough to read with few models, narrow enough to fit many.
  const double bar = std::clamp(480.0 / static_cast<double>(groups * std::max<std::size_t>(models, 1)), 10.0, 32.0);
  const double gap = 18;
  const double group_width = static_cast<double>(models) * bar + gap;
  const double width = left + right + static_cast<double>(groups) * group_width;
  const double height = upper + plot_height + bottom;
  auto y_of = [&](double value) { return upper + plot_height * (1.0 - value / top); };
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "<svg id=\"bar-chart\" width=\"%.0f\" height=\"%.0f\" "
                "viewBox=\"0 0 %.0f %.0f\" role=\"img\" aria-label=\"RMS marker error per model and split\">",
                width, height, width, height);
  out += buffer;
  for (double tick = 0.0; tick <= top + 1e-9 * top; tick += step) {
    std::snprintf(buffer, sizeof buffer,
                  "<line class=\"grid\" x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\"/>"
                  "<text class=\"tick\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%g</text>",
                  left, width - right, y_of(tick), y_of(tick), left - 6, y_of(tick) + 4, tick);
    out += buffer;
  }
  std::snprintf(buffer, sizeof buffer,
                "<text class=\"axis\" transform=\"translate(14 %.1f) rotate(-90)\" text-anchor=\"middle\">RMS error (mm)</text>",
                upper + plot_height / 2);
  out += buffer;
  for (std::size_t g = 0; g < groups; ++g) {
    const double x0 = left + gap / 2 + static_cast<double>(g) * group_width;
    for (std::size_t m = 0; m < models; ++m) {
      const EvalCell c = cell(g, m);
      if (!std::isfinite(c.mean)) continue;
      const double x = x0 + static_cast<double>(m) * bar;
      std::snprintf(buffer, sizeof buffer,
                    "<rect class=\"bar\" x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"><title>",
                    x, y_of(c.mean), bar - 2, plot_height - (y_of(c.mean) - upper), kColours[m % 8]);
      out += buffer;
      append_escaped(out, result.models[m]);
      out += (g + 1 < groups ? ", split " + std::to_string(g + 1) : std::string(", mean over splits")) + ": " +
             fixed(c.mean) + " ± " + fixed(c.std) + " mm</title></rect>";
      if (c.std > 0.0 && std::isfinite(c.std)) {
        const double xc = x + (bar - 2) / 2;
        std::snprintf(buffer, sizeof buffer,
                      "<line class=\"whisker\" x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\"/>", xc, xc,
                      y_of(std::max(0.0, c.mean - c.std)), y_of(c.mean + c.std));
        out += buffer;
      }
    }
    std::snprintf(buffer, sizeof buffer, "<text class=\"group\" x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">",
                  x0 + static_cast<double>(models) * bar / 2, upper + plot_height + 18);
    out += buffer;
    out += g + 1 < groups ? "split " + std::to_string(g + 1) : std::string("mean");
    out += "</text>";
  }
  out += "</svg>\n<ul class=\"legend\">";
  for (std::size_t m = 0; m < models; ++m) {
    out += "<li><span style=\"background:";
    out += kColours[m % 8];
    out += "\"></span>";
    append_escaped(out, result.models[m]);
    out += "</li>";
  }
  out += "</ul>\n";
}

}  // namespace

std::string evaluation_report_html(const EvalResult& result, const nlohmann::ordered_json& config,
                                   const std::string& title) {
  if (result.conditions.empty() || result.rms.size() != result.conditions.size() ||
      result.rms[0].size() != result.models.size())
    throw InvalidArgument("evaluation_report_html: the result has " + std::to_string(result.conditions.size()) +
                          " conditions, " + std::to_string(result.rms.size()) + " tables of cells and " +
                          std::to_string(result.models.size()) + " models; expected a result of evaluate()");
  std::string out;
  report_detail::begin_page(out, title);
  out += "<header><h1>";
  append_escaped(out, title);
  out += "</h1><p class=\"sub\">" + std::to_string(result.models.size()) + " models, " +
         std::to_string(result.splits.size()) + " splits, " + std::to_string(result.conditions.size() - 1) +
         (result.conditions.size() == 2 ? " noise condition" : " noise conditions") + "</p></header>\n<section><h2>Table I: RMS marker error (mm), clean test data</h2>";
  append_table_one(out, result);
  out += "</section>\n<section><h2>RMS marker error per split (mm)</h2>";
  append_bar_chart(out, result);
  out += "</section>\n";
  if (result.conditions.size() > 1) {
    out += "<section><h2>Table II: RMS marker error (mm) under test-time noise, mean ± std over splits</h2>";
    append_table_two(out, result);
    out += "</section>\n";
  }
  out += "<section><h2>Configuration</h2><pre id=\"configuration\">";
  append_escaped(out, config.dump(2));
  out += "</pre></section>\n";
  nlohmann::ordered_json data = results_to_json(result);
  data["config"] = config;
  report_detail::append_json_script(out, "fetrans-data", data.dump());
  report_detail::end_page(out, report_detail::kEvaluationScript);
  return out;
}

void write_evaluation_report(const std::string& path, const EvalResult& result, const nlohmann::ordered_json& config,
                             const std::string& title) {
  write_file_atomically(path, evaluation_report_html(result, config, title));
}

}  // namespace fetrans
