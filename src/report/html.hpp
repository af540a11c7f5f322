#pragma once
// Pieces both HTML reports share: escaping, the page shell with its error trap, data embedded
// as JSON, and compact number arrays.

#include <cstddef>
#include <string>
#include <string_view>

namespace fetrans::report_detail {

/// Appends `text` with &, <, >, " and ' escaped.
void append_escaped(std::string& out, std::string_view text);
std::string escaped(std::string_view text);

/// Appends `<!DOCTYPE html>` … `<body>`: the title, the styles, and first of all a script that
/// records every uncaught error and console.error in the page (data-errors on <body>, and the
/// messages in #fetrans-errors), so that a test in a headless browser can read them.
void begin_page(std::string& out, std::string_view title, std::string_view extra_css = {});
/// Appends the scripts (inline) and closes the page.
void end_page(std::string& out, std::string_view script);

/// Appends `<script type="application/json" id="...">json</script>`, with every "</" in the
/// JSON written "<\/" so that no string inside can close the element.
void append_json_script(std::string& out, std::string_view id, std::string_view json);

/// Appends a JSON array of `n` values spaced `stride` apart, rounded to `decimals` decimals
/// (0 to 6), trailing zeros dropped; NaN and infinities as null.
void append_number_array(std::string& out, const double* values, std::size_t n, std::ptrdiff_t stride = 1,
                         int decimals = 2);

/// Appends `{"origin":[...],"quantum":q,"encoding":"int16-base64","data":"..."}` for a matrix
/// read row by row (frame after frame): each value as the nearest origin[column] + q · k with k
/// a little-endian int16, base64-encoded, and k = −32768 for NaN. The origin is each column's
/// mean over its finite values, q the coarser of 0.01 and max |value − origin| / 32767, so a
/// long take costs 2.7 bytes a value and decodes without JSON.parse.
/// @param rows  #frames × #columns, row-major (e.g. MotionClip::data transposed)
void append_int16_base64(std::string& out, const double* rows, std::size_t frames, std::size_t columns);

/// The page's styles and scripts (assets.cpp).
extern const char* const kPageCss;
extern const char* const kErrorTrapScript;
extern const char* const kPlayerScript;
extern const char* const kEvaluationScript;

}  // namespace fetrans::report_detail
