#pragma once
/// @file quoted.h
/// Private: a string as a TOML basic string ("a \"b\"", control characters escaped), shared by
/// the scenario saver and the messages that quote a text value, so that both write it alike.

#include <string>
#include <string_view>

#include <fmt/format.h>

namespace suspsim::detail {

inline std::string Quoted(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
          out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(ch)));
        } else {
          out += ch;
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace suspsim::detail
