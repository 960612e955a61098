#pragma once

#include <string>
#include <string_view>

namespace slalom::scene {

// `text` as XML 1.0 character data or attribute value: & < > " ' escaped; characters XML 1.0 forbids
// (controls other than tab, newline, return; U+FFFE, U+FFFF) and bytes that are not UTF-8 replaced by
// U+FFFD, so any course name gives valid XML.
std::string xml_escape(std::string_view text);

}  // namespace slalom::scene
