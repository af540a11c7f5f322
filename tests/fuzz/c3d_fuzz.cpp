// libFuzzer target: the C3D reader (read_c3d_file, which keeps parameters, residuals and
// analog samples) on arbitrary bytes. The reader maps a file, so each input is written to a
// file of this process first.

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "fetrans/io/c3d.hpp"
#include "fuzz_support.hpp"

namespace {

const std::string& input_path() {
  static const std::string path = [] {
    const char* tmp = std::getenv("TMPDIR");
    return std::string(tmp && *tmp ? tmp : "/tmp") + "/fetrans-fuzz-c3d-" + std::to_string(::getpid()) + ".c3d";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fetrans;
  {
    std::ofstream out(input_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  for (const bool allow_truncated : {false, true}) {
    fuzz::run([&] {
      C3dReadOptions options;
      options.allow_truncated = allow_truncated;
      const C3dFile file = read_c3d_file(input_path(), options);
      fuzz::check_clip(file.clip);
      fuzz::expect(file.residuals.rows() == file.clip.frames() &&
                       file.residuals.cols() == file.clip.markers(),
                   "one residual per point and frame");
      fuzz::expect(file.analog.size() == 0 || file.analog.rows() == file.clip.frames(),
                   "analog samples for every frame");
    });
  }
  return 0;
}
