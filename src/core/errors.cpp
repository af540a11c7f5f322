#include "fetrans/core/errors.hpp"

namespace fetrans {

ParseError::ParseError(const std::string& file, Line line, const std::string& what)
    : Error(file + ":" + std::to_string(line.value) + ": " + what),
      file_(file),
      line_(line.value),
      detail_(what) {}

ParseError::ParseError(const std::string& file, ByteOffset offset, const std::string& what)
    : Error(file + ": byte " + std::to_string(offset.value) + ": " + what),
      file_(file),
      byte_offset_(offset.value),
      detail_(what) {}

ParseError::ParseError(const std::string& file, const std::string& what)
    : Error(file + ": " + what), file_(file), detail_(what) {}

IoError::IoError(const std::string& path, const std::string& what)
    : Error(path + ": " + what), path_(path) {}

NumericalError::NumericalError(std::int64_t epoch, const std::string& quantity,
                               const std::string& what)
    : Error("epoch " + std::to_string(epoch) + ": " + quantity + ": " + what),
      epoch_(epoch),
      quantity_(quantity) {}

int exit_code(const std::exception& e) noexcept {
  if (dynamic_cast<const InvalidArgument*>(&e)) return 2;
  if (dynamic_cast<const NumericalError*>(&e)) return 3;
  return 1;
}

}  // namespace fetrans
