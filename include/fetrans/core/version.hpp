#pragma once
/// @file version.hpp
/// The library version: the one definition that CMake and pyproject.toml read.

#define FETRANS_VERSION_MAJOR 0
#define FETRANS_VERSION_MINOR 1
#define FETRANS_VERSION_PATCH 0
#define FETRANS_VERSION_STRING "0.1.0"

namespace fetrans {

/// The library version as "major.minor.patch".
inline constexpr const char* version() { return FETRANS_VERSION_STRING; }

}  // namespace fetrans
