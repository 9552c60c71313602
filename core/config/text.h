// text.h — small string helpers shared by the properties parser and the validator (internal).
#pragma once

#include <string>
#include <string_view>

namespace swarmsim::config_text {

// the text without leading and trailing spaces, tabs, CR, LF, FF and VT
std::string_view trim(std::string_view text);

// a key name: [A-Za-z_][A-Za-z0-9_.]*
bool isKeyName(std::string_view text);

// true when a properties line `key = TEXT` reads back exactly TEXT: no '#' (it starts a
// comment), no control byte (a line break, NUL, an escape), no surrounding whitespace
bool isWritableValue(std::string_view text);

// the position of the first control byte (below 0x20 except tab, or 0x7F), or npos
size_t findControlByte(std::string_view text);

// the text in lower case (ASCII)
std::string lowerCase(std::string_view text);

}  // namespace swarmsim::config_text
