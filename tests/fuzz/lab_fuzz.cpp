// libFuzzer target: the .lab reader (sniff_lab and parse_lab, every flavour) on arbitrary text.

#include <cstdint>
#include <string>

#include "fetrans/io/lab.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fetrans;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const LabFormat format = sniff_lab(text);
  fuzz::run([&] {
    const PhonemeTrack track = parse_lab(text, "fuzz.lab");
    fuzz::expect(format != LabFormat::Transcript, "a transcript is refused");
    fuzz::check_intervals(track.intervals);
    for (const auto& i : track.intervals) hts_phone(i.label);
  });
  return 0;
}
