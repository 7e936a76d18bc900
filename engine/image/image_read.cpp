// readImage: tells PNG from EXR by signature, not by extension, so a misnamed file still
// reads and a garbage file gets a clear message.
#include "image/image.h"

#include "image/exr_io.h"
#include "image/image_limits.h"
#include "image/png_io.h"

#include <array>
#include <algorithm>
#include <fstream>

namespace gbr {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::array<unsigned char, 4> kExrSignature = {0x76, 0x2f, 0x31, 0x01};

}  // namespace

Result<ImageRGBA> readImage(const std::filesystem::path& path) {
    if (auto ok = image_detail::checkReadableFile(path); !ok) return std::unexpected(ok.error());
    std::ifstream in(path, std::ios::binary);
    std::array<unsigned char, 8> head{};
    in.read(reinterpret_cast<char*>(head.data()), head.size());
    const std::size_t got = std::size_t(in.gcount());
    if (got == head.size() && std::equal(kPngSignature.begin(), kPngSignature.end(), head.begin()))
        return image_detail::readPng(path);
    if (got >= kExrSignature.size() &&
        std::equal(kExrSignature.begin(), kExrSignature.end(), head.begin()))
        return image_detail::readExrRGBA(path);
    return badInput(path.string() + ": not a PNG or OpenEXR file (unknown signature)");
}

}  // namespace gbr
