// Error text for the reference module: concatenates strings and numbers (GCC 12's libstdc++
// has no <format>). Doubles print in their shortest round-trip form.
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <type_traits>

namespace gbr::reference {

inline void appendPiece(std::string& out, std::string_view s) { out += s; }
inline void appendPiece(std::string& out, const char* s) { out += s; }
inline void appendPiece(std::string& out, const std::string& s) { out += s; }
template <class T>
    requires std::is_arithmetic_v<T>
void appendPiece(std::string& out, T value) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, ec == std::errc{} ? end : buf);
}

template <class... Pieces>
std::string message(const Pieces&... pieces) {
    std::string out;
    (appendPiece(out, pieces), ...);
    return out;
}

}  // namespace gbr::reference
