#include "fetrans/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "fetrans/core/errors.hpp"

namespace fetrans {

namespace {

std::string os_error(const std::string& what, int err) {
  return what + ": " + std::strerror(err);
}

// Closes the descriptor and removes the temporary file unless released: the failure path.
class TempFile {
 public:
  TempFile(const std::string& target) {
    const std::filesystem::path p(target);
    const std::string dir = p.has_parent_path() ? p.parent_path().string() : std::string(".");
    name_ = (std::filesystem::path(dir) / ("." + p.filename().string() + ".tmpXXXXXX")).string();
    fd_ = ::mkstemp(name_.data());
    if (fd_ < 0) throw IoError(target, os_error("cannot create a temporary file in " + dir, errno));
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!name_.empty()) ::unlink(name_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  int fd() const { return fd_; }
  const std::string& name() const { return name_; }
  int close() {
    const int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }
  void release() { name_.clear(); }

 private:
  std::string name_;
  int fd_ = -1;
};

}  // namespace

void write_file_atomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) throw IoError(path, "empty output path");
  TempFile temp(path);
  const char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(temp.fd(), p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(path, os_error("cannot write", errno));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // mkstemp creates the file 0600; give it the permissions an ordinary new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(temp.fd(), 0666 & ~mask) != 0) throw IoError(path, os_error("cannot chmod", errno));
  if (::fsync(temp.fd()) != 0) throw IoError(path, os_error("cannot flush to disk", errno));
  if (temp.close() != 0) throw IoError(path, os_error("cannot close", errno));
  if (::rename(temp.name().c_str(), path.c_str()) != 0)
    throw IoError(path, os_error("cannot replace the file", errno));
  temp.release();
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::string& out)>& produce) {
  std::string bytes;
  produce(bytes);
  write_file_atomically(path, bytes);
}

std::string read_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(path, os_error("cannot open", errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw IoError(path, "is not a readable file");
  }
  // Read straight into the string at its known size; grow it for files that are still growing
  // or report no size (pipes).
  std::string bytes(st.st_size > 0 ? static_cast<std::size_t>(st.st_size) : std::size_t{0}, '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == bytes.size()) bytes.resize(bytes.size() + (1 << 16));
    const ssize_t n = ::read(fd, bytes.data() + used, bytes.size() - used);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw IoError(path, os_error("cannot read", err));
    }
    if (n == 0) break;
    used += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(used);
  return bytes;
}

}  // namespace fetrans
