// Text from an untrusted file (a JSON string, a uri, a PNG chunk tag, a library's message
// quoting the file), made safe to put into a one-line error message.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace gbr {

// `text` with ASCII control characters and DEL written as escapes (\n, \r, \t, \xNN), so a
// message stays on one line and cannot move the terminal's cursor. Other bytes, UTF-8
// included, are kept.
inline std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (c == '\r') {
            out += "\\r";
        } else if (c == '\t') {
            out += "\\t";
        } else {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\x%02x", byte);
            out += escape;
        }
    }
    return out;
}

}  // namespace gbr
