#pragma once
/// @file fetrans.hpp
/// Umbrella header: everything in the library.

#include "fetrans/core/errors.hpp"
#include "fetrans/core/parallel.hpp"
#include "fetrans/core/params.hpp"
#include "fetrans/core/random.hpp"
#include "fetrans/core/types.hpp"
#include "fetrans/core/version.hpp"
