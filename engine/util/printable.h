// Text from an untrusted file (a chunk tag, a name, a library's message quoting the file),
// made safe to put into a one-line error message.
#pragma once

#include <string>
#include <string_view>

namespace gbr {

// `text` with every byte outside printable ASCII (control characters, newlines, bytes of
// broken or foreign encodings) replaced by '?'.
inline std::string printable(std::string_view text) {
    std::string out(text);
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
    return out;
}

}  // namespace gbr
