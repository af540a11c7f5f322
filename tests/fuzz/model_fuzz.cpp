// libFuzzer target: the model file reader (JSON parse, then TransferModel::from_json) on
// arbitrary text. A model that loads must save again (to_json), as `transfer` relies on it.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "fetrans/transfer/transfer_model.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fetrans;
  const auto j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return 0;  // TransferModel::load turns this into a ParseError
  fuzz::run([&] {
    const TransferModel model = TransferModel::from_json(j, "fuzz.json");
    model.to_json();
  });
  return 0;
}
