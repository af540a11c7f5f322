#pragma once
// Paths and seeds for tests: fixture paths come from CMake (never the working directory),
// the real-data folder from FETRANS_REALDATA, the base seed from FETRANS_TEST_SEED.

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "fetrans/core/errors.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"

namespace fetrans::testing {

/// A file under data/fixtures/.
inline std::filesystem::path fixture_path(const std::string& name) {
  return std::filesystem::path(FETRANS_FIXTURE_DIR) / name;
}

/// The real-data folder (../shared/realdata), or an empty path when FETRANS_REALDATA is unset or
/// does not exist. Use FETRANS_REQUIRE_REALDATA() to skip with a message.
inline std::filesystem::path realdata_dir() {
  const char* dir = std::getenv("FETRANS_REALDATA");
  if (!dir || !*dir || !std::filesystem::is_directory(dir)) return {};
  return std::filesystem::path(dir);
}

/// The base seed of random tests: FETRANS_TEST_SEED when set (to explore), else a fixed value.
inline std::uint64_t test_seed() {
  const char* text = std::getenv("FETRANS_TEST_SEED");
  return text && *text ? std::strtoull(text, nullptr, 10) : 20141209u;
}

/// A fresh, empty temporary directory for one test, unique to this process (left behind for
/// debugging; the system's temporary folder is cleaned by the OS).
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() /
             ("fetrans-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The message of the error of type E that f() throws, or "<no error>" when it throws none.
template <class E = ::fetrans::Error, class F>
std::string error_of(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return "<no error>";
}

/// How many times `what` occurs in `text` (overlapping occurrences counted).
inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// A rows × cols matrix of independent N(0, scale²) draws from `rng`.
template <class Scalar = double>
Matrix<Scalar> normal_matrix(Index rows, Index cols, RandomStream& rng, double scale = 1.0) {
  Matrix<Scalar> m(rows, cols);
  for (Index c = 0; c < cols; ++c)
    for (Index r = 0; r < rows; ++r) m(r, c) = static_cast<Scalar>(scale * rng.normal());
  return m;
}

}  // namespace fetrans::testing

#define FETRANS_REQUIRE_REALDATA()                                                   \
  do {                                                                               \
    if (::fetrans::testing::realdata_dir().empty())                                  \
      GTEST_SKIP() << "FETRANS_REALDATA is not set to ../shared/realdata; skipping"; \
  } while (0)
