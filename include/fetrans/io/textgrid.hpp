#pragma once
/// @file textgrid.hpp
/// Praat TextGrid files, as the Montreal Forced Aligner and Praat write them.
///
/// Reading accepts the long and the short text formats (both are a free-form stream of numbers,
/// "strings" with "" escaping a quote, and <flags>; `!` starts a comment; anything else, such as
/// `xmin =` or `item [1]:`, is decoration), UTF-8 (with or without a BOM) and UTF-16 LE / BE with
/// a BOM, interval tiers and point tiers (`TextTier`). Empty intervals are kept (they are
/// silence). Overlapping or backwards intervals, non-finite numbers and truncated files throw
/// ParseError with the file and the line.

#include <string>
#include <vector>

#include "fetrans/io/labels.hpp"

namespace fetrans {

/// The tiers of a TextGrid file, in file order.
std::vector<LabelTier> read_textgrid(const std::string& path);

/// The same from text already in memory; `source` names it in errors.
std::vector<LabelTier> parse_textgrid(const std::string& bytes, const std::string& source);

/// Writes tiers to a TextGrid in Praat's long text format, UTF-8, atomically. The grid spans
/// [xmin, xmax] seconds. Throws InvalidArgument for xmax < xmin, intervals outside the grid,
/// overlapping or backwards intervals, or non-finite times; IoError when it cannot write.
void write_textgrid(const std::string& path, const std::vector<LabelTier>& tiers, double xmin,
                    double xmax);

/// The text write_textgrid() writes.
std::string format_textgrid(const std::vector<LabelTier>& tiers, double xmin, double xmax);

/// The phone tier of a Montreal Forced Aligner grid: the tier named `phones`, or
/// `<speaker> - phones` (the first such tier when several speakers are present, or the one of
/// `speaker` when given), as a PhonemeTrack whose source is "<source> (tier <name>)". Throws
/// InvalidArgument listing the tier names when there is none, or when it is a point tier.
PhonemeTrack phone_tier(const std::vector<LabelTier>& tiers, const std::string& source,
                        const std::string& speaker = {});

/// read_textgrid() then phone_tier().
PhonemeTrack read_textgrid_phones(const std::string& path, const std::string& speaker = {});

}  // namespace fetrans
