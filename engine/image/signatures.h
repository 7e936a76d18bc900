// Image formats told apart by their first bytes (never by the file name's extension).
#pragma once

#include <algorithm>
#include <array>
#include <string_view>

namespace gbr::image_signature {

namespace detail {
template <std::size_t N>
bool startsWith(std::string_view bytes, const std::array<unsigned char, N>& signature) {
    return bytes.size() >= N &&
           std::equal(signature.begin(), signature.end(),
                      reinterpret_cast<const unsigned char*>(bytes.data()));
}
}  // namespace detail

inline bool isPng(std::string_view bytes) {
    return detail::startsWith(bytes, std::array<unsigned char, 8>{0x89, 'P', 'N', 'G', '\r', '\n',
                                                                  0x1a, '\n'});
}
inline bool isJpeg(std::string_view bytes) {
    return detail::startsWith(bytes, std::array<unsigned char, 3>{0xff, 0xd8, 0xff});
}
inline bool isExr(std::string_view bytes) {
    return detail::startsWith(bytes, std::array<unsigned char, 4>{0x76, 0x2f, 0x31, 0x01});
}

}  // namespace gbr::image_signature
