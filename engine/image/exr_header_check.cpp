// checkExrHeader: a walk over the EXR header bytes (OpenEXR file layout, "Header"), done before
// Imf::InputFile sees them. OpenEXR 3.1 trusts the header: it allocates an attribute at its
// declared size (a 392-byte file asked for 2 GiB) and its line buffers and offset tables from
// the data window and tile size (a 583-byte file claiming a window 2^30 pixels wide spent 10 s
// allocating). Found by fuzzing: tests/data/fuzz-regressions/image/.
#include "image/exr_io.h"

#include "image/image_limits.h"

#include <Iex.h>

#include <cstring>

namespace gbr::image_detail {
namespace {

// A NUL-terminated attribute or type name, at most 255 bytes (OpenEXR's long-name limit).
std::string readName(Imf::IStream& stream) {
    std::string text;
    char c = 0;
    while (true) {
        stream.read(&c, 1);
        if (c == 0) return text;
        if (text.size() == 255) throw Iex::InputExc("header: a name is longer than 255 bytes");
        text += c;
    }
}

// Every EXR field is little-endian.
template <class T>
T readLittleEndian(Imf::IStream& stream) {
    char bytes[sizeof(T)];
    stream.read(bytes, int(sizeof(T)));
    T value;
    std::memcpy(&value, bytes, sizeof(T));
    return value;
}

// The attribute's value, when it is one OpenEXR sizes allocations by.
Result<void> checkValue(Imf::IStream& stream, const std::string& attribute,
                        const std::string& type, std::int32_t size, const std::string& name,
                        const std::string& part) {
    if (attribute == "dataWindow" && type == "box2i" && size == 16) {
        const auto x0 = readLittleEndian<std::int32_t>(stream);
        const auto y0 = readLittleEndian<std::int32_t>(stream);
        const auto x1 = readLittleEndian<std::int32_t>(stream);
        const auto y1 = readLittleEndian<std::int32_t>(stream);
        if (auto ok = checkImageSize(name, std::int64_t(x1) - x0 + 1, std::int64_t(y1) - y0 + 1);
            !ok)
            return badInput(ok.error().message + " (dataWindow of " + part + ")");
    } else if (attribute == "tiles" && type == "tiledesc" && size == 9) {
        const auto x = readLittleEndian<std::uint32_t>(stream);
        const auto y = readLittleEndian<std::uint32_t>(stream);
        if (x < 1 || y < 1 || x > std::uint32_t(kMaxImageSide) || y > std::uint32_t(kMaxImageSide))
            return badInput(name + ": EXR header: tile size " + sizeText(x, y) + " of " + part +
                            " is outside 1.." + std::to_string(kMaxImageSide) + " per side");
    }
    return {};
}

}  // namespace

Result<void> checkExrHeader(Imf::IStream& stream, std::uint64_t file_bytes,
                            const std::string& name) {
    char preamble[8];
    stream.read(preamble, 8);  // magic number, then version (byte 4) and flags (bytes 5..7)
    const bool deep = (preamble[5] & 0x08) != 0;
    const bool multipart = (preamble[5] & 0x10) != 0;
    if (deep) return badInput(name + ": EXR holds deep (non-image) data, which gbr does not read");
    for (int index = 0;; ++index) {
        const std::string part = "part " + std::to_string(index);
        for (int attribute = 0;; ++attribute) {
            const std::string attribute_name = readName(stream);
            if (attribute_name.empty()) break;  // an empty name ends a header
            const std::string type = readName(stream);
            const auto size = readLittleEndian<std::int32_t>(stream);
            const std::uint64_t position = stream.tellg();
            if (size < 0 || position > file_bytes || std::uint64_t(size) > file_bytes - position)
                return badInput(name + ": EXR header: attribute " + std::to_string(attribute) +
                                " of " + part + " declares " + std::to_string(size) +
                                " bytes, more than the file holds (" +
                                std::to_string(file_bytes) + " bytes in all)");
            if (auto ok = checkValue(stream, attribute_name, type, size, name, part); !ok)
                return ok;
            stream.seekg(position + std::uint64_t(size));
        }
        if (!multipart) break;
        // In a multi-part file the headers end with an empty header (a lone NUL).
        const std::uint64_t next = stream.tellg();
        if (readLittleEndian<char>(stream) == 0) break;
        stream.seekg(next);
    }
    stream.seekg(0);
    return {};
}

}  // namespace gbr::image_detail
