#include "fetrans/eval/tables.hpp"

#include <cstdio>
#include <sstream>

namespace fetrans {

namespace {

std::string fixed(double value, int decimals = 2) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string plus_minus(const EvalCell& cell) { return fixed(cell.mean) + " ± " + fixed(cell.std); }

const char* target_name(NoiseTarget target) {
  switch (target) {
    case NoiseTarget::None: return "none";
    case NoiseTarget::Input: return "input";
    case NoiseTarget::History: return "history";
    case NoiseTarget::Both: return "both";
  }
  return "";
}

}  // namespace

std::string table_one_markdown(const EvalResult& result) {
  std::ostringstream out;
  out << "| model |";
  for (std::size_t s = 0; s < result.splits.size(); ++s) out << " split " << s + 1 << " |";
  out << " mean ± std |\n|---|";
  for (std::size_t s = 0; s <= result.splits.size(); ++s) out << "---:|";
  out << "\n";
  for (std::size_t m = 0; m < result.models.size(); ++m) {
    out << "| " << result.models[m] << " |";
    for (const auto& cell : result.rms[0][m]) {
      out << " " << fixed(cell.mean);
      if (cell.runs > 1) out << " ± " << fixed(cell.std);
      out << " |";
    }
    out << " " << plus_minus(result.over_splits(0, m)) << " |\n";
  }
  return out.str();
}

std::string table_two_markdown(const EvalResult& result) {
  if (result.conditions.size() <= 1) return "";
  std::ostringstream out;
  out << "| model |";
  for (const auto& condition : result.conditions) out << " " << condition.label() << " |";
  out << "\n|---|";
  for (std::size_t c = 0; c < result.conditions.size(); ++c) out << "---:|";
  out << "\n";
  for (std::size_t m = 0; m < result.models.size(); ++m) {
    out << "| " << result.models[m] << " |";
    for (std::size_t c = 0; c < result.conditions.size(); ++c)
      out << " " << plus_minus(result.over_splits(c, m)) << " |";
    out << "\n";
  }
  return out.str();
}

std::string results_csv(const EvalResult& result) {
  std::ostringstream out;
  out << "condition,target,sigma,model,split,rms_mm,rms_std_mm,runs\n";
  for (std::size_t c = 0; c < result.conditions.size(); ++c)
    for (std::size_t m = 0; m < result.models.size(); ++m)
      for (std::size_t s = 0; s < result.splits.size(); ++s) {
        const auto& cell = result.rms[c][m][s];
        out << c << "," << target_name(result.conditions[c].target) << ","
            << detail::format_real(result.conditions[c].sigma) << "," << result.models[m] << ","
            << s + 1 << "," << detail::format_real(cell.mean) << ","
            << detail::format_real(cell.std) << "," << cell.runs << "\n";
      }
  return out.str();
}

nlohmann::ordered_json results_to_json(const EvalResult& result) {
  nlohmann::ordered_json j;
  j["models"] = result.models;
  auto conditions = nlohmann::ordered_json::array();
  for (const auto& condition : result.conditions)
    conditions.push_back({{"label", condition.label()},
                          {"target", target_name(condition.target)},
                          {"sigma", condition.sigma}});
  j["conditions"] = conditions;
  auto splits = nlohmann::ordered_json::array();
  for (const auto& split : result.splits) splits.push_back({{"train", split.train}, {"test", split.test}});
  j["splits"] = splits;
  auto rms = nlohmann::ordered_json::array();
  for (std::size_t c = 0; c < result.conditions.size(); ++c) {
    auto per_model = nlohmann::ordered_json::object();
    for (std::size_t m = 0; m < result.models.size(); ++m) {
      auto cells = nlohmann::ordered_json::array();
      for (const auto& cell : result.rms[c][m])
        cells.push_back({{"rms_mm", cell.mean}, {"std_mm", cell.std}, {"runs", cell.runs}});
      const auto summary = result.over_splits(c, m);
      per_model[result.models[m]] = {{"splits", cells},
                                     {"mean_mm", summary.mean},
                                     {"std_mm", summary.std}};
    }
    rms.push_back(per_model);
  }
  j["rms"] = rms;
  auto fit = nlohmann::ordered_json::object();
  for (std::size_t m = 0; m < result.models.size(); ++m) fit[result.models[m]] = result.fit_seconds[m];
  j["fit_seconds"] = fit;
  return j;
}

}  // namespace fetrans
