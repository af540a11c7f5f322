// The HTML preview of a transfer (the page `fetrans report` writes), as an object that shows
// itself inline in a notebook (_repr_html_) and can be saved.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/report/transfer_report.hpp"

namespace fetrans::python {

namespace {

/// A prepared report and its page.
struct TransferReport {
  TransferReportData data;
  std::string html;
};

/// A Motion as given, or the motion file at a path (its source is the path, as in the CLI).
std::optional<MotionClip> motion_of(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<MotionClip>(value)) return value.cast<MotionClip>();
  const std::string path = path_string(value);
  py::gil_scoped_release release;
  return read_motion(path);
}

std::optional<PhonemeTrack> labels_of(const py::object& value) {
  if (value.is_none()) return std::nullopt;
  const std::string path = path_string(value);
  py::gil_scoped_release release;
  return read_phones(path);
}

/// `text` inside a double-quoted HTML attribute.
std::string attribute_escaped(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '"')
      out += "&quot;";
    else
      out += ch;
  }
  return out;
}

}  // namespace

void bind_report(py::module_& m) {
  py::class_<TransferReport>(m, "TransferReport",
                             "The HTML preview of one transfer: a notebook shows it inline; save() "
                             "writes the page fetrans report writes.")
      .def_property_readonly("html", [](const TransferReport& r) { return r.html; },
                             "the self-contained page (inline script and styles, no network)")
      .def_property_readonly("title", [](const TransferReport& r) { return r.data.title; }, "the page's heading")
      .def_property_readonly("details", [](const TransferReport& r) { return json_to_data(r.data.details); },
                             "the key/value table of the page (model, input, seed, truth alignment, ...)")
      .def_property_readonly("input", [](const TransferReport& r) { return r.data.input; },
                             "the neutral take, stabilised (a Motion)")
      .def_property_readonly("output", [](const TransferReport& r) { return r.data.output; },
                             "the generated take, head-fixed (a Motion)")
      .def_property_readonly("truth", [](const TransferReport& r) { return r.data.truth; },
                             "the true emotional take, stabilised and aligned to the input (a Motion), or None")
      .def_property_readonly("frame_error", [](const TransferReport& r) { return r.data.frame_error(); },
                             "#frames: RMS marker error (mm) against the truth, or against the input without one")
      .def_property_readonly("overall_error", [](const TransferReport& r) { return r.data.overall_error(); },
                             "the paper's RMS marker error (mm, pooled over every frame and marker) against the truth, "
                             "or the input without one: what fetrans transfer --truth prints")
      .def(
          "save",
          [](const TransferReport& r, const py::object& path) {
            const std::string p = path_string(path);
            py::gil_scoped_release release;
            write_transfer_report(p, r.data);
          },
          py::arg("path"), "Writes the page atomically (the bytes fetrans report writes).")
      .def("_repr_html_", [](const TransferReport& r) {
        // In an iframe: the page is a whole document with its own script and styles.
        return "<iframe srcdoc=\"" + attribute_escaped(r.html) +
               "\" style=\"width:100%;height:720px;border:0\" sandbox=\"allow-scripts\"></iframe>";
      })
      .def("__repr__", [](const TransferReport& r) {
        return "TransferReport('" + r.data.title + "', " + std::to_string(r.data.input.frames()) + " frames)";
      });

  m.def(
      "report",
      [](const py::object& model, const py::object& input, const py::object& out, const py::object& labels,
         const py::object& truth, const py::object& truth_labels, std::int64_t seed, double intensity,
         const std::string& emotion) {
        TransferOptions options;  // keep_head_motion stays off: the page compares head-fixed clips
        options.seed = seed;
        options.intensity = intensity;
        validate(options);
        const SelectedModel transfer = select_model(model, emotion);
        const MotionClip take = *motion_of(input);
        const auto input_labels = labels_of(labels);
        const auto truth_take = motion_of(truth);
        const auto truth_track = labels_of(truth_labels);
        const std::optional<std::string> out_path = out.is_none() ? std::nullopt : std::optional(path_string(out));
        TransferReport r;
        {
          py::gil_scoped_release release;
          r.data = prepare_transfer_report(*transfer.model, take, input_labels, truth_take, truth_track, options);
          if (!transfer.file.empty()) r.data.details["model file"] = transfer.file;  // as the CLI
          r.html = transfer_report_html(r.data);
          if (out_path) write_transfer_report(*out_path, r.data);
        }
        return r;
      },
      py::arg("model"), py::arg("input"), py::arg("out") = py::none(), py::kw_only(), py::arg("labels") = py::none(),
      py::arg("truth") = py::none(), py::arg("truth_labels") = py::none(), py::arg("seed") = 1,
      py::arg("intensity") = 1.0, py::arg("emotion") = "",
      "The HTML preview of transferring `input` (a Motion or a motion file) with `model` (a "
      "TransferModel, ModelBank or model file; emotion picks a bank's model): the input, the "
      "output and, given `truth` (the true emotional take), the truth aligned as training aligns "
      "pairs, with the error over time and the input's phones (`labels`, a label file). Writes "
      "`out` when given (the same file as `fetrans report` with the same arguments) and returns "
      "a TransferReport, which a notebook displays inline. seed and intensity as in TransferModel.transfer.");
}

}  // namespace fetrans::python
