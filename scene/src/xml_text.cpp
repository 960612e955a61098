#include "slalom/scene/xml_text.hpp"

namespace slalom::scene {

std::string xml_escape(std::string_view s) {
  constexpr std::string_view kReplacement = "\xEF\xBF\xBD";
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u < 0x80) {
      switch (s[i]) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default: out += (u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f ? kReplacement : s.substr(i, 1);
      }
      ++i;
      continue;
    }
    // A multi-byte UTF-8 sequence: its length from the lead byte, then continuation bytes only.
    const std::size_t length = u >= 0xF0 && u < 0xF5 ? 4 : u >= 0xE0 ? 3 : u >= 0xC2 && u < 0xE0 ? 2 : 0;
    bool valid = length > 0 && i + length <= s.size();
    for (std::size_t k = 1; valid && k < length; ++k) valid = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
    // U+FFFE and U+FFFF are not XML characters either.
    if (valid && length == 3 && u == 0xEF && static_cast<unsigned char>(s[i + 1]) == 0xBF &&
        static_cast<unsigned char>(s[i + 2]) >= 0xBE)
      valid = false;
    out += valid ? s.substr(i, length) : kReplacement;
    i += valid ? length : 1;
  }
  return out;
}

}  // namespace slalom::scene
