#include "fetrans/io/label_io.hpp"

#include <cctype>
#include <filesystem>

#include "fetrans/core/errors.hpp"
#include "fetrans/io/lab.hpp"
#include "fetrans/io/textgrid.hpp"

namespace fetrans {

PhonemeTrack read_phones(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".textgrid") return read_textgrid_phones(path);
  if (ext == ".lab") return read_lab(path);
  throw InvalidArgument(path + ": unknown label file extension '" + ext +
                        "', expected .TextGrid or .lab");
}

}  // namespace fetrans
