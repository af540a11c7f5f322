#pragma once
/// @file lab.hpp
/// `.lab` label files. Several formats share the extension; the reader sniffs the content:
/// - HTK: `start end label [score ...]`, times in 100 ns units (only the first transcription
///   of a multi-level file, up to a `///` line, is read);
/// - HTS full-context labels: HTK labels whose name is a context string
///   (`x^x-sil+hh=iy@...`); the phone is between the '-' and the '+';
/// - ESPS / Festival / wavesurfer (xwaves): a header ending in a line `#`, then
///   `end_time colour label` in seconds, each line the end of its segment;
/// - seconds: `start end label` with decimal times in seconds (Audacity-style label tracks);
/// - an untimed transcript (a Montreal Forced Aligner *input*): refused, saying what it is.

#include <string>

#include "fetrans/io/labels.hpp"

namespace fetrans {

/// What a `.lab` file holds.
enum class LabFormat { Htk, HtsFullContext, Esps, Seconds, Transcript };

/// The format of .lab text (see the file comment). Never throws.
LabFormat sniff_lab(const std::string& text);

/// Reads a timed .lab file as a track (source = path). Throws ParseError with the file and the
/// line for an untimed transcript (saying so), malformed lines, non-finite or negative times,
/// and intervals that go backwards or overlap.
PhonemeTrack read_lab(const std::string& path);

/// The same from text in memory; `source` names it in errors.
PhonemeTrack parse_lab(const std::string& text, const std::string& source);

/// The phone of an HTS full-context label (`a^b-c+d=e@...` -> "c"); other labels unchanged.
std::string hts_phone(const std::string& label);

/// Writes the track as an HTK label file (times rounded to 100 ns) atomically. Throws
/// InvalidArgument for negative, non-finite, backwards or overlapping intervals, or labels
/// with spaces; IoError when it cannot write.
void write_lab(const std::string& path, const PhonemeTrack& track);

}  // namespace fetrans
