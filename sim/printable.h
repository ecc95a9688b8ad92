#pragma once

#include <string>
#include <string_view>

namespace farlab {

// Bytes of a file, or a name read from one, made safe for a one-line message: valid UTF-8 text stays
// as it is; line breaks and tabs become \n, \r, \t, and other control characters (C0, DEL, C1) and
// bytes that are not UTF-8 become \xNN, so a message is always one line of valid UTF-8.
std::string printable(std::string_view bytes);

}  // namespace farlab
