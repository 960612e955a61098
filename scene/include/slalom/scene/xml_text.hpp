#pragma once

#include <string>
#include <string_view>

namespace slalom::scene {

// `text` as XML 1.0 character data or attribute value: & < > " ' escaped, and the control characters XML
// cannot carry (all below 0x20 but tab, newline and carriage return) dropped.
std::string xml_escape(std::string_view text);

}  // namespace slalom::scene
