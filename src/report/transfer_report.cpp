#include "fetrans/report/transfer_report.hpp"

#include <cmath>

#include "fetrans/core/errors.hpp"
#include "fetrans/eval/metrics.hpp"
#include "fetrans/io/atomic_file.hpp"
#include "fetrans/report/wireframe.hpp"
#include "fetrans/transfer/truth.hpp"
#include "html.hpp"

namespace fetrans {

using report_detail::append_escaped;
using report_detail::append_number_array;

namespace {

void check_like_input(const MotionClip& input, const MotionClip& clip, const std::string& what) {
  const std::string name = what + (clip.source.empty() ? "" : " (" + clip.source + ")");
  if (clip.dims != input.dims || clip.markers() != input.markers() || clip.frames() != input.frames())
    throw ShapeError("TransferReportData: the " + name + " has " + std::to_string(clip.frames()) + " frames of " +
                     std::to_string(clip.markers()) + " " + std::to_string(clip.dims) + "D markers; the input has " +
                     std::to_string(input.frames()) + " of " + std::to_string(input.markers()) + " " +
                     std::to_string(input.dims) + "D");
  if (clip.data.cols() != input.data.cols())
    throw ShapeError("TransferReportData: the " + name + " has " + std::to_string(clip.data.cols()) +
                     " columns; the input has " + std::to_string(input.data.cols()));
  for (std::size_t m = 0; m < input.marker_names.size(); ++m)
    if (strip_subject_prefix(clip.marker_names[m]) != strip_subject_prefix(input.marker_names[m]))
      throw ShapeError("TransferReportData: marker " + std::to_string(m) + " of the " + name + " is '" +
                       clip.marker_names[m] + "'; the input's is '" + input.marker_names[m] + "'");
}

// The mean of each column over its finite values (NaN where a column has none).
RowVectorXd finite_mean(const MatrixXd& X) {
  RowVectorXd mean(X.cols());
  for (Index c = 0; c < X.cols(); ++c) {
    double sum = 0.0;
    Index count = 0;
    for (Index t = 0; t < X.rows(); ++t)
      if (std::isfinite(X(t, c))) {
        sum += X(t, c);
        ++count;
      }
    mean(c) = count > 0 ? sum / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN();
  }
  return mean;
}

void append_json_string(std::string& out, const std::string& text) { out += nlohmann::json(text).dump(); }

void append_clip(std::string& out, const std::string& name, const std::string& role, const MotionClip& clip) {
  out += "{\"name\":";
  append_json_string(out, name);
  out += ",\"role\":";
  append_json_string(out, role);
  out += ",\"values\":";
  // Row-major (frame after frame), so that the page reads a frame as one contiguous slice.
  const MatrixXd rows = clip.data.transpose();
  report_detail::append_int16_base64(out, rows.data(), static_cast<std::size_t>(clip.frames()),
                                     static_cast<std::size_t>(clip.data.cols()));
  out += '}';
}

}  // namespace

void TransferReportData::validate() const {
  input.validate();
  if (input.frames() == 0) throw ShapeError("TransferReportData: the input has no frames");
  check_like_input(input, output, "output");
  if (truth) check_like_input(input, *truth, "truth");
}

VectorXd TransferReportData::frame_error() const {
  return frame_rms_error(output.data, truth ? truth->data : input.data, input.dims);
}

double TransferReportData::overall_error() const {
  return rms_marker_error(output.data, truth ? truth->data : input.data, input.dims);
}

TransferReportData prepare_transfer_report(const TransferModel& model, const MotionClip& neutral_take,
                                           const std::optional<PhonemeTrack>& labels,
                                           const std::optional<MotionClip>& truth_take,
                                           const std::optional<PhonemeTrack>& truth_labels,
                                           const TransferOptions& options) {
  HeadFixedTransfer transfer = model.transfer_head_fixed(neutral_take, options);
  if (labels) check_track_fits(*labels, static_cast<double>(transfer.input.frames()) / transfer.input.fps,
                               model.align_params().warp.label_tolerance);
  TransferReportData data;
  data.from = model.from();
  data.to = model.to();
  data.title = "fetrans: " + model.from() + " → " + model.to() +
               (neutral_take.source.empty() ? std::string() : ", " + neutral_take.source);
  data.details["model"] = model.model().kind();
  data.details["input"] = neutral_take.source;
  data.details["seed"] = options.seed;
  data.details["intensity"] = options.intensity;
  if (labels) data.details["labels"] = labels->source;
  if (truth_take) {
    TruthComparison truth = compare_with_truth(model, transfer, *truth_take, labels ? &*labels : nullptr,
                                               truth_labels ? &*truth_labels : nullptr);
    data.details["truth"] = truth_take->source;
    data.details["truth alignment"] = truth.alignment;
    if (truth_labels) data.details["truth labels"] = truth_labels->source;
    data.truth = std::move(truth.truth);
  }
  data.input = std::move(transfer.input);
  data.input.source = neutral_take.source;
  data.output = std::move(transfer.output);
  data.labels = labels;
  return data;
}

VectorXd frame_rms_error(const Eigen::Ref<const MatrixXd>& a, const Eigen::Ref<const MatrixXd>& b, int dims) {
  if (dims != 2 && dims != 3) throw InvalidArgument("frame_rms_error: dims (" + std::to_string(dims) + ") must be 2 or 3");
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.cols() % dims != 0)
    throw ShapeError("frame_rms_error: the clips are " + std::to_string(a.rows()) + "x" + std::to_string(a.cols()) +
                     " and " + std::to_string(b.rows()) + "x" + std::to_string(b.cols()) + " with " +
                     std::to_string(dims) + "D markers");
  const Index markers = a.cols() / dims;
  VectorXd rms(a.rows());
  for (Index t = 0; t < a.rows(); ++t) {
    double sum = 0.0;
    Index count = 0;
    for (Index m = 0; m < markers; ++m) {
      const double squared = (a.row(t).segment(m * dims, dims) - b.row(t).segment(m * dims, dims)).squaredNorm();
      if (std::isnan(squared)) continue;  // a gap in either
      sum += squared;
      ++count;
    }
    rms(t) = count > 0 ? std::sqrt(sum / static_cast<double>(count)) : std::numeric_limits<double>::quiet_NaN();
  }
  return rms;
}

std::string transfer_report_html(const TransferReportData& data) {
  data.validate();
  const MotionClip& input = data.input;
  const Index markers = input.markers();
  const int dims = input.dims;

  // The wireframe and the views come from the input's mean pose.
  const RowVectorXd mean = finite_mean(input.data);
  const MatrixXd pose = Eigen::Map<const MatrixXd>(mean.data(), dims, markers).transpose();
  const std::vector<ViewAxes> views = view_axes(pose);
  const auto links = wireframe_links(pose);

  const bool has_truth = data.truth.has_value();
  const VectorXd error = data.frame_error();
  const double overall = data.overall_error();
  const std::string error_label = has_truth ? "RMS error, generated vs true " + data.to + " (mm)"
                                            : "RMS difference, generated " + data.to + " vs " + data.from + " input (mm)";

  nlohmann::ordered_json meta;
  meta["format"] = "fetrans-report";
  meta["kind"] = "transfer";
  meta["version"] = 1;
  meta["title"] = data.title;
  meta["fps"] = input.fps;
  meta["frames"] = input.frames();
  meta["dims"] = dims;
  meta["markers"] = input.marker_names;
  meta["links"] = links;
  auto view_json = nlohmann::ordered_json::array();
  const char* view_names[] = {"front", "side"};
  for (std::size_t v = 0; v < views.size(); ++v)
    view_json.push_back({{"name", view_names[v]},
                         {"right_axis", views[v].right_axis}, {"up_axis", views[v].up_axis},
                         {"right_sign", views[v].right_sign}, {"up_sign", views[v].up_sign}});
  meta["views"] = view_json;
  meta["error_label"] = error_label;
  meta["error_rms_mm"] = std::isfinite(overall) ? nlohmann::ordered_json(overall) : nlohmann::ordered_json();
  auto labels = nlohmann::ordered_json::array();
  if (data.labels)
    for (const auto& interval : data.labels->intervals)
      labels.push_back({{"start", interval.start}, {"end", interval.end}, {"label", interval.label}});
  meta["labels"] = labels;
  meta["details"] = data.details;

  // The large arrays are written directly: a million numbers through nlohmann objects would
  // cost an allocation each.
  std::string json = meta.dump();
  json.pop_back();  // the closing brace
  json += ",\"clips\":[";
  append_clip(json, data.from + " input", "input", input);
  json += ',';
  append_clip(json, "generated " + data.to, "output", data.output);
  if (has_truth) {
    json += ',';
    append_clip(json, "true " + data.to, "truth", *data.truth);
  }
  json += "],\"error\":";
  append_number_array(json, error.data(), static_cast<std::size_t>(error.size()), 1, 3);
  json += '}';

  std::string out;
  out.reserve(json.size() + 64 * 1024);
  report_detail::begin_page(out, data.title);
  out += "<header><h1>";
  append_escaped(out, data.title);
  out += "</h1>\n<p class=\"sub\">";
  char line[256];
  std::snprintf(line, sizeof line, "%lld frames at %g fps (%.2f s), %lld %dD markers, %zu links",
                static_cast<long long>(input.frames()), input.fps, static_cast<double>(input.frames()) / input.fps,
                static_cast<long long>(markers), dims, links.size());
  out += line;
  if (std::isfinite(overall)) {
    out += "; ";
    append_escaped(out, error_label);
    std::snprintf(line, sizeof line, " over the take: <b id=\"error-overall\">%.2f</b>", overall);
    out += line;
  }
  out += "</p></header>\n"
         "<section id=\"player\"><canvas id=\"views\" width=\"960\" height=\"480\"></canvas>\n"
         "<div class=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
         "<input id=\"scrub\" type=\"range\" min=\"0\" step=\"1\" value=\"0\" max=\"";
  out += std::to_string(input.frames() - 1);
  out += "\" aria-label=\"frame\"><label>speed <select id=\"speed\">"
         "<option value=\"0.1\">0.1×</option><option value=\"0.25\">0.25×</option>"
         "<option value=\"0.5\">0.5×</option><option value=\"1\" selected>1×</option>"
         "<option value=\"2\">2×</option></select></label>"
         "<span id=\"readout\"></span></div></section>\n"
         "<section id=\"curve-section\"><h2>";
  append_escaped(out, error_label);
  out += "</h2><canvas id=\"curve\" width=\"960\" height=\"200\"></canvas>"
         "<p class=\"hint\">Click or drag on the curve to move the player; space plays and pauses, ← → step.</p></section>\n"
         "<section><h2>Details</h2><table class=\"details\">";
  for (auto it = data.details.begin(); it != data.details.end(); ++it) {
    out += "<tr><th>";
    append_escaped(out, it.key());
    out += "</th><td>";
    append_escaped(out, it->is_string() ? it->get<std::string>() : it->dump());
    out += "</td></tr>";
  }
  out += "</table></section>\n";
  report_detail::append_json_script(out, "fetrans-data", json);
  report_detail::end_page(out, report_detail::kPlayerScript);
  return out;
}

void write_transfer_report(const std::string& path, const TransferReportData& data) {
  const std::string html = transfer_report_html(data);
  write_file_atomically(path, html);
}

}  // namespace fetrans
