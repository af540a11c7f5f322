// libFuzzer target: the CSV reader (parse_csv) on arbitrary text, in each column layout. The
// source name carries a unit word, as a user's file name would.

#include <cstdint>
#include <string>

#include "fetrans/io/csv.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fetrans;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const CsvLayout layout : {CsvLayout::Auto, CsvLayout::Markers, CsvLayout::OpenFace2d, CsvLayout::OpenFace3d}) {
    CsvReadOptions options;
    options.layout = layout;
    fuzz::run([&] { fuzz::check_clip(parse_csv(text, "fuzz_cm.csv", options)); });
  }
  return 0;
}
