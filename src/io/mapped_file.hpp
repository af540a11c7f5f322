#pragma once
// Internal: a read-only memory map of a whole file, so that binary readers decode straight from
// the page cache without copying the file into a buffer first.

#include <cstddef>
#include <string>

namespace fetrans::io_detail {

class MappedFile {
 public:
  /// Maps `path`; throws IoError naming it when it cannot be opened, is not a regular file, or
  /// cannot be mapped. An empty file maps to size 0.
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace fetrans::io_detail
