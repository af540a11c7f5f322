#pragma once
/// @file errors.hpp
/// The error hierarchy. Every message says where, what, and the offending value, e.g.
/// "Pca::fit: n_components (40) exceeds the data's 30 dimensions".
/// The CLI maps each class to an exit code (exit_code()); Python maps them to
/// ValueError (InvalidArgument, ShapeError, ParseError), OSError (IoError) and
/// RuntimeError (NumericalError, Error).

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace fetrans {

/// Base of every error fetrans throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// A value outside what a function accepts (a parameter out of range, an unknown name).
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

/// Matrix or sequence dimensions that do not fit together.
class ShapeError : public InvalidArgument {
 public:
  using InvalidArgument::InvalidArgument;
};

/// Malformed file content. Knows the file and the position: a 1-based line for text formats,
/// a 0-based byte offset for binary ones.
class ParseError : public Error {
 public:
  struct Line {
    std::int64_t value;
  };
  struct ByteOffset {
    std::int64_t value;
  };

  ParseError(const std::string& file, Line line, const std::string& what);
  ParseError(const std::string& file, ByteOffset offset, const std::string& what);
  /// For errors that concern the file as a whole (empty file, wrong kind of file).
  ParseError(const std::string& file, const std::string& what);

  const std::string& file() const noexcept { return file_; }
  std::optional<std::int64_t> line() const noexcept { return line_; }
  std::optional<std::int64_t> byte_offset() const noexcept { return byte_offset_; }
  /// The message without the "file:position: " prefix.
  const std::string& detail() const noexcept { return detail_; }

 private:
  std::string file_;
  std::optional<std::int64_t> line_;
  std::optional<std::int64_t> byte_offset_;
  std::string detail_;
};

/// The operating system refused (file missing, not writable, disk full).
class IoError : public Error {
 public:
  IoError(const std::string& path, const std::string& what);
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

/// A computation went non-finite or diverged. Training errors name the epoch and the
/// parameter (or quantity) that diverged.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& what) : Error(what) {}
  NumericalError(std::int64_t epoch, const std::string& quantity, const std::string& what);

  std::optional<std::int64_t> epoch() const noexcept { return epoch_; }
  const std::string& quantity() const noexcept { return quantity_; }

 private:
  std::optional<std::int64_t> epoch_;
  std::string quantity_;
};

/// Process exit code for an exception, as the CLI reports it: 2 for a bad argument (the user
/// can fix the command line), 3 for a numerical failure (try other parameters), 1 for anything
/// else, bad or missing input files included.
int exit_code(const std::exception& e) noexcept;

}  // namespace fetrans
