// libFuzzer target: the TextGrid reader (parse_textgrid, then phone_tier as the pipeline uses
// it) on arbitrary bytes (UTF-8, UTF-16 with a BOM, or neither).

#include <cstdint>
#include <string>

#include "fetrans/io/textgrid.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fetrans;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::run([&] {
    const auto tiers = parse_textgrid(bytes, "fuzz.TextGrid");
    for (const auto& tier : tiers) {
      if (tier.is_point_tier) {
        for (const auto& p : tier.intervals) fuzz::expect(p.start == p.end, "a point has start == end");
      } else {
        fuzz::check_intervals(tier.intervals);
      }
    }
    fuzz::check_intervals(phone_tier(tiers, "fuzz.TextGrid").intervals);
  });
  return 0;
}
