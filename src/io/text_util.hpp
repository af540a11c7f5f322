#pragma once
// Internal to the text readers (TextGrid, .lab, TRC, CSV): encoding detection, line splitting,
// strict number parsing, and shortest round-trip number formatting.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fetrans/core/errors.hpp"

namespace fetrans::text_detail {

/// The text as UTF-8 without a byte order mark: UTF-8 (BOM optional) is checked and passed
/// through, UTF-16 LE / BE with a BOM converted. Throws ParseError naming `source` and the line
/// of the first invalid sequence.
std::string to_utf8(const std::string& bytes, const std::string& source);

/// The lines of `text` (LF, CRLF or CR endings), without their endings.
std::vector<std::string_view> split_lines(std::string_view text);

/// `text` without leading and trailing spaces, tabs, CR and LF.
std::string_view trim(std::string_view text);

/// Parses all of `text` (trimmed) as a finite double; false when it is not one (including NaN
/// and infinities, which callers report as errors).
bool parse_double(std::string_view text, double& out);

/// Whether `text` is "nan" in any case (a gap in CSV and TRC cells); no allocation.
bool is_nan_cell(std::string_view text);

/// Whether `text` (trimmed) spells NaN or an infinity, so that errors can say so.
bool is_non_finite_spelling(std::string_view text);

/// Shortest decimal that reads back as the same double ("0.1", "1e-07", "2").
std::string format_double(double value);
/// The same, appended to `out` (for writers of large tables).
void append_double(std::string& out, double value);

/// Fields of one delimited line (no quoting: TRC, CSV of numbers, whitespace-separated .lab
/// lines when delimiter is ' ', which also splits on tabs and collapses runs).
std::vector<std::string_view> split_fields(std::string_view line, char delimiter);

/// `text` with control characters (and with `ascii_only` every byte from 0x80) as \xNN, for
/// quoting file content in a one-line message.
std::string printable(std::string_view text, bool ascii_only = false);

/// `e` with the file content its message quotes made printable: control characters (a NUL or a
/// line break in a marker name would cut or split the one-line message) as \xNN, and with
/// `ascii_only` (binary formats, whose names need not be UTF-8) every byte from 0x80 too.
ParseError printable(const ParseError& e, bool ascii_only = false);

/// read(), with a ParseError it throws passed through printable().
template <class F>
auto with_printable_errors(F&& read, bool ascii_only = false) -> decltype(read()) {
  try {
    return read();
  } catch (const ParseError& e) {
    throw printable(e, ascii_only);
  }
}

/// Millimetres per unit for a length unit as motion files spell it (mm, cm, m, in and their long
/// forms, any case; empty means mm), or 0 when unknown.
double millimetres_per_unit(std::string_view units);

}  // namespace fetrans::text_detail
