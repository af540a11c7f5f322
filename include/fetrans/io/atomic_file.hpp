#pragma once
/// @file atomic_file.hpp
/// Atomic file writes: every writer in fetrans goes through these, so that a crash, a full disk
/// or an exception half-way never leaves a truncated file where a good one was.

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace fetrans {

/// Writes `bytes` to `path` atomically: the bytes go to a temporary file in the same folder,
/// which is flushed to disk (fsync) and then renamed over `path`. On any failure the previous
/// file at `path` (if any) is left intact, the temporary file is removed, and IoError naming
/// `path` is thrown.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// As above, with the content produced by `produce` appending to a string (for writers that
/// build their output in memory). An exception thrown by `produce` propagates unchanged and
/// nothing is written.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::string& out)>& produce);

/// Reads the whole file into memory in one go. Throws IoError naming `path` when it cannot be
/// opened or read.
std::string read_file(const std::string& path);

}  // namespace fetrans
