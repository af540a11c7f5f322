#pragma once
/// @file evaluation_report.hpp
/// The HTML report of an evaluation: one self-contained page (no network) with Table I (RMS
/// marker error per split, mean ± std over splits), Table II (under test-time noise, when the
/// evaluation had noise conditions), an SVG bar chart of the models per split and the
/// configuration the evaluation ran with.

#include <nlohmann/json.hpp>
#include <string>

#include "fetrans/eval/protocol.hpp"

namespace fetrans {

/// The page as a string. `config` is shown as given (e.g. the corpus, the emotion pair and every
/// parameter's effective value); `title` is the page's heading.
std::string evaluation_report_html(const EvalResult& result, const nlohmann::ordered_json& config,
                                   const std::string& title = "fetrans evaluation");
/// Writes the page atomically (IoError naming `path` on failure).
void write_evaluation_report(const std::string& path, const EvalResult& result, const nlohmann::ordered_json& config,
                             const std::string& title = "fetrans evaluation");

}  // namespace fetrans
