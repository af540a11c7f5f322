#include "html.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <vector>

namespace fetrans::report_detail {

void append_escaped(std::string& out, std::string_view text) {
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
}

std::string escaped(std::string_view text) {
  std::string out;
  append_escaped(out, text);
  return out;
}

void begin_page(std::string& out, std::string_view title, std::string_view extra_css) {
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"generator\" content=\"fetrans\">\n<title>";
  append_escaped(out, title);
  out += "</title>\n<script>";
  out += kErrorTrapScript;
  out += "</script>\n<style>";
  out += kPageCss;
  out += extra_css;
  out += "</style>\n</head>\n<body data-status=\"loading\" data-errors=\"0\">\n";
}

void end_page(std::string& out, std::string_view script) {
  out += "<pre id=\"fetrans-errors\" hidden></pre>\n<script>";
  out += script;
  out += "</script>\n</body>\n</html>\n";
}

void append_json_script(std::string& out, std::string_view id, std::string_view json) {
  out += "<script type=\"application/json\" id=\"";
  append_escaped(out, id);
  out += "\">";
  out.reserve(out.size() + json.size() + 64);
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  out += "</script>\n";
}

void append_number_array(std::string& out, const double* values, std::size_t n, std::ptrdiff_t stride,
                         int decimals) {
  static constexpr std::int64_t kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000};
  decimals = decimals < 0 ? 0 : decimals > 6 ? 6 : decimals;
  const std::int64_t scale = kScale[decimals];
  out.reserve(out.size() + n * 8 + 2);
  out += '[';
  char buffer[32];
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) out += ',';
    const double x = values[static_cast<std::ptrdiff_t>(i) * stride];
    // Beyond ±1e12 (no marker is there) the integer form would overflow: plain %g.
    if (!std::isfinite(x)) {
      out += "null";
      continue;
    }
    if (std::abs(x) >= 1e12) {
      std::snprintf(buffer, sizeof buffer, "%.6g", x);
      out += buffer;
      continue;
    }
    // Integer units of 10^-decimals: one rounding, no locale, trailing zeros easy to drop.
    std::int64_t units = std::llround(x * static_cast<double>(scale));
    if (units < 0) {
      out += '-';
      units = -units;
    }
    std::int64_t whole = units / scale, fraction = units % scale;
    int digits = decimals;
    while (digits > 0 && fraction % 10 == 0) {
      fraction /= 10;
      --digits;
    }
    int length = std::snprintf(buffer, sizeof buffer, "%lld", static_cast<long long>(whole));
    if (digits > 0) length += std::snprintf(buffer + length, sizeof buffer - static_cast<std::size_t>(length),
                                            ".%0*lld", digits, static_cast<long long>(fraction));
    out.append(buffer, static_cast<std::size_t>(length));
  }
  out += ']';
}

void append_int16_base64(std::string& out, const double* rows, std::size_t frames, std::size_t columns) {
  std::vector<double> origin(columns, 0.0);
  std::vector<std::size_t> count(columns, 0);
  for (std::size_t t = 0; t < frames; ++t)
    for (std::size_t c = 0; c < columns; ++c) {
      const double x = rows[t * columns + c];
      if (std::isfinite(x)) {
        origin[c] += x;
        ++count[c];
      }
    }
  for (std::size_t c = 0; c < columns; ++c) origin[c] = count[c] > 0 ? origin[c] / static_cast<double>(count[c]) : 0.0;
  double spread = 0.0;
  for (std::size_t t = 0; t < frames; ++t)
    for (std::size_t c = 0; c < columns; ++c) {
      const double x = rows[t * columns + c];
      if (std::isfinite(x)) spread = std::max(spread, std::abs(x - origin[c]));
    }
  const double quantum = std::max(0.01, spread / 32767.0);

  out += "{\"encoding\":\"int16-base64\",\"quantum\":";
  out += nlohmann::json(quantum).dump();
  out += ",\"origin\":";
  append_number_array(out, origin.data(), columns, 1, 6);
  out += ",\"data\":\"";
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::size_t n = frames * columns;
  std::vector<std::uint16_t> words(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rows[i];
    // |x − origin| ≤ spread ≤ 32767 q, so k is in range; −32768 is kept for the gaps.
    const long k = std::isfinite(x) ? std::lround((x - origin[i % columns]) / quantum) : -32768;
    words[i] = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(k, -32768L, 32767L)));
  }
  auto byte_at = [&](std::size_t b) -> unsigned { return (words[b / 2] >> (8 * (b % 2))) & 0xffu; };
  out.reserve(out.size() + (2 * n + 2) / 3 * 4 + 4);
  const std::size_t bytes = 2 * n;
  for (std::size_t b = 0; b < bytes; b += 3) {
    const unsigned b0 = byte_at(b), b1 = b + 1 < bytes ? byte_at(b + 1) : 0, b2 = b + 2 < bytes ? byte_at(b + 2) : 0;
    out += kAlphabet[b0 >> 2];
    out += kAlphabet[((b0 & 3u) << 4) | (b1 >> 4)];
    out += b + 1 < bytes ? kAlphabet[((b1 & 15u) << 2) | (b2 >> 6)] : '=';
    out += b + 2 < bytes ? kAlphabet[b2 & 63u] : '=';
  }
  out += "\"}";
}

}  // namespace fetrans::report_detail
