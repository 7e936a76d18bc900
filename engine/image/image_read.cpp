// readImage: tells PNG from EXR by signature, not by extension, so a misnamed file still
// reads and a garbage file gets a clear message.
#include "image/image.h"

#include "image/exr_io.h"
#include "image/image_limits.h"
#include "image/png_io.h"
#include "image/signatures.h"
#include "util/file_read.h"

#include <array>
#include <fstream>

namespace gbr {
namespace {

enum class Format { Png, Exr, Unknown };

Format formatOf(std::string_view head) {
    if (image_signature::isPng(head)) return Format::Png;
    if (image_signature::isExr(head)) return Format::Exr;
    return Format::Unknown;
}

std::unexpected<Error> unknownFormat(const std::string& name) {
    return badInput(name + ": not a PNG or OpenEXR file (unknown signature)");
}

}  // namespace

Result<ImageRGBA> readImageFromMemory(std::string_view bytes, const std::string& name) {
    switch (formatOf(bytes)) {
        case Format::Png: return image_detail::decodePng(bytes, name);
        case Format::Exr: {
            image_detail::MemoryIStream stream(bytes, name);
            return image_detail::readExrRGBA(stream, bytes.size(), name);
        }
        case Format::Unknown: break;
    }
    return unknownFormat(name);
}

Result<ImageRGBA> readImage(const std::filesystem::path& path) {
    if (auto ok = image_detail::checkReadableFile(path); !ok) return std::unexpected(ok.error());
    std::ifstream in(path, std::ios::binary);
    std::array<char, 8> head{};
    in.read(head.data(), head.size());
    switch (formatOf(std::string_view(head.data(), std::size_t(in.gcount())))) {
        case Format::Png: {
            auto bytes = readFileCapped(path, kMaxPngFileBytes);
            if (!bytes) return std::unexpected(std::move(bytes.error()));
            return image_detail::decodePng(*bytes, path.string());
        }
        case Format::Exr: return image_detail::readExrRGBA(path);
        case Format::Unknown: break;
    }
    return unknownFormat(path.string());
}

}  // namespace gbr
