#pragma once
/// @file label_io.hpp
/// Reading the phones of a take by the label file's extension: .TextGrid or .lab (any case).

#include <string>

#include "fetrans/io/labels.hpp"

namespace fetrans {

/// The phones of a label file: the MFA phone tier of a TextGrid (phone_tier()), or a timed .lab
/// file (read_lab()). Throws InvalidArgument naming the path for another extension, and what
/// those readers throw.
PhonemeTrack read_phones(const std::string& path);

}  // namespace fetrans
