#include "fuzzyforce/io/json.hpp"

namespace fuzzyforce {

void append_json_literal(std::string& out, std::string_view s, JsonTarget target) {
  constexpr char kHex[] = "0123456789abcdef";
  const bool script = target == JsonTarget::kHtmlScript;
  out.reserve(out.size() + s.size() + 2);
  out += '"';
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (u < 0x20 || (script && (c == '<' || c == '>' || c == '&'))) {
          out += "\\u00";
          out += kHex[u >> 4];
          out += kHex[u & 0xf];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

std::string json_literal(std::string_view s, JsonTarget target) {
  std::string out;
  append_json_literal(out, s, target);
  return out;
}

}  // namespace fuzzyforce
