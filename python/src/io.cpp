// Motion and label files. MotionClip is bound as `Motion`, whose `data` is a NumPy copy shaped
// #frames × #markers × dims (the library keeps #frames × (#markers · dims), column m·dims + a).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "fetrans/core/errors.hpp"
#include "fetrans/io/label_io.hpp"
#include "fetrans/io/motion_io.hpp"

namespace fetrans::python {

namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

py::array_t<double> clip_array(const MotionClip& clip) {
  const Index frames = clip.frames(), markers = clip.markers();
  py::array_t<double> out({frames, markers, static_cast<Index>(clip.dims)});
  // A C-order frames × markers × dims array is a row-major frames × (markers·dims) matrix.
  Eigen::Map<RowMajor>(out.mutable_data(), frames, markers * clip.dims) = clip.data;
  return out;
}

void set_clip_array(MotionClip& clip, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 3)
    throw ShapeError("Motion.data: expected a #frames × #markers × dims array, got " +
                     std::to_string(a.ndim()) + " dimensions");
  const Index frames = a.shape(0), markers = a.shape(1), dims = a.shape(2);
  if (dims != 2 && dims != 3)
    throw ShapeError("Motion.data: dims (the last axis) must be 2 or 3, got " + std::to_string(dims));
  if (!clip.marker_names.empty() && markers != clip.markers())
    throw ShapeError("Motion.data: " + std::to_string(markers) + " markers but the motion has " +
                     std::to_string(clip.markers()) + " marker names");
  clip.dims = static_cast<int>(dims);
  clip.data = Eigen::Map<const RowMajor>(a.data(), frames, markers * dims);
}

}  // namespace

std::string path_string(const py::handle& path) {
  return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
}

py::object json_to_data(const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    py::dict d;
    for (const auto& [key, item] : value.items()) d[py::str(key)] = json_to_data(item);
    return std::move(d);
  }
  if (value.is_array()) {
    py::list l;
    for (const auto& item : value) l.append(json_to_data(item));
    return std::move(l);
  }
  if (value.is_boolean()) return py::bool_(value.get<bool>());
  if (value.is_number_unsigned()) return py::int_(value.get<std::uint64_t>());
  if (value.is_number_integer()) return py::int_(value.get<std::int64_t>());
  if (value.is_number()) return py::float_(value.get<double>());
  if (value.is_string()) return py::str(value.get<std::string>());
  return py::none();
}

void bind_io(py::module_& m) {
  py::class_<MotionClip>(m, "Motion",
                         "One take of marker motion in mm: data is #frames × #markers × dims "
                         "(NaN in all of a marker's axes = a gap), with fps and marker names.")
      .def(py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& data, double fps,
                       std::optional<std::vector<std::string>> marker_names, std::string source) {
             MotionClip clip;
             set_clip_array(clip, data);
             if (marker_names) {
               clip.marker_names = std::move(*marker_names);
             } else {
               for (Index i = 0; i < data.shape(1); ++i) clip.marker_names.push_back("M" + std::to_string(i + 1));
             }
             clip.fps = fps;
             clip.source = std::move(source);
             clip.validate();
             return clip;
           }),
           py::arg("data"), py::arg("fps") = 100.0, py::arg("marker_names") = py::none(),
           py::arg("source") = "",
           "data: #frames × #markers × dims (2 or 3) in mm, NaN = gap; marker_names default M1, M2, ...")
      .def_property(
          "data", [](const MotionClip& c) { return clip_array(c); },
          [](MotionClip& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            set_clip_array(c, a);
          },
          "#frames × #markers × dims float64 array in mm (a copy; assign a new array to change it)")
      .def_property_readonly("dims", [](const MotionClip& c) { return c.dims; }, "2 or 3")
      .def_readwrite("fps", &MotionClip::fps, "frames per second")
      .def_readwrite("marker_names", &MotionClip::marker_names, "one name per marker (a copy)")
      .def_readwrite("source", &MotionClip::source, "where it came from (a path), for messages")
      .def_property_readonly("frames", &MotionClip::frames, "number of frames")
      .def_property_readonly("markers", &MotionClip::markers, "number of markers")
      .def("gap_count", &MotionClip::gap_count, "number of (frame, marker) cells that are gaps")
      .def("select", &MotionClip::select, py::arg("names"), "a Motion with just the named markers, in that order")
      .def("__repr__",
           [](const MotionClip& c) {
             return "Motion(" + std::to_string(c.frames()) + " frames × " + std::to_string(c.markers()) +
                    " markers × " + std::to_string(c.dims) + ", " + py::repr(py::float_(c.fps)).cast<std::string>() +
                    " fps" + (c.source.empty() ? "" : ", '" + c.source + "'") + ")";
           })
      .def(py::pickle(
          [](const MotionClip& c) { return py::make_tuple(clip_array(c), c.fps, c.marker_names, c.source); },
          [](const py::tuple& t) {
            MotionClip clip;
            clip.marker_names = t[2].cast<std::vector<std::string>>();
            set_clip_array(clip, t[0].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>());
            clip.fps = t[1].cast<double>();
            clip.source = t[3].cast<std::string>();
            return clip;
          }));

  m.def(
      "read_motion",
      [](const py::object& path) {
        const std::string p = path_string(path);
        py::gil_scoped_release release;
        return read_motion(p);
      },
      py::arg("path"),
      "Reads a .c3d, .trc or .csv motion file (by extension): a Motion in mm, gaps NaN. "
      "OSError (IoError) when unreadable, ValueError (ParseError) when malformed.");
  m.def(
      "write_motion",
      [](const py::object& path, const MotionClip& motion) {
        const std::string p = path_string(path);
        const MotionClip clip = motion;  // another thread may change the Motion meanwhile
        py::gil_scoped_release release;
        write_motion(p, clip);
      },
      py::arg("path"), py::arg("motion"),
      "Writes a Motion atomically as .c3d, .trc or .csv (by extension); C3D and TRC need 3D.");
  m.def(
      "read_labels",
      [](const py::object& path) {
        const std::string p = path_string(path);
        PhonemeTrack track;
        {
          py::gil_scoped_release release;
          track = read_phones(p);
        }
        py::list out;
        for (const auto& i : track.intervals) out.append(py::make_tuple(i.start, i.end, i.label));
        return out;
      },
      py::arg("path"),
      "The phones of a .TextGrid (its phone tier) or timed .lab file: a list of "
      "(start_s, end_s, label) tuples in time order.");
}

}  // namespace fetrans::python
