// User input as an error or warning message may show it: escaped and shortened, so that no input
// can put terminal escape sequences, NUL bytes, line breaks or megabytes into a message.
// Header-only, so that every layer (the strategy parser too) quotes input the same way.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "imbbop/io/limits.h"

namespace imbbop::io {

// text with every byte outside printable ASCII (0x20..0x7e) written as \xNN (two hex digits),
// at most max_chars bytes of text shown and then "..." if there was more.
inline std::string Escaped(std::string_view text,
                           std::size_t max_chars = limits::kMaxQuotedChars) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  const std::size_t shown = text.size() < max_chars ? text.size() : max_chars;
  out.reserve(shown + 3);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
    }
  }
  if (shown < text.size()) out += "...";
  return out;
}

}  // namespace imbbop::io
