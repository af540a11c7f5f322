#pragma once
/// @file tables.hpp
/// The evaluation's results as the paper's tables, in Markdown (for people and docs), CSV (for
/// spreadsheets and pandas: one row per condition × model × split) and JSON (everything).
/// Table I: RMS marker error (mm) per split and mean ± std over splits, clean test data.
/// Table II: mean ± std over splits per noise condition.

#include <nlohmann/json.hpp>
#include <string>

#include "fetrans/eval/protocol.hpp"

namespace fetrans {

std::string table_one_markdown(const EvalResult& result);
/// Empty when the evaluation had no noise conditions.
std::string table_two_markdown(const EvalResult& result);
/// condition,target,sigma,model,split,rms_mm,rms_std_mm,runs
std::string results_csv(const EvalResult& result);
nlohmann::ordered_json results_to_json(const EvalResult& result);

}  // namespace fetrans
