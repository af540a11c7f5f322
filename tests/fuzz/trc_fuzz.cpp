// libFuzzer target: the TRC reader (parse_trc) on arbitrary text.

#include <cstdint>
#include <string>

#include "fetrans/io/trc.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  fetrans::fuzz::run([&] { fetrans::fuzz::check_clip(fetrans::parse_trc(text, "fuzz.trc")); });
  return 0;
}
