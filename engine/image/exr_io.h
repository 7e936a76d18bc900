// EXR reading (internal: the public entry points are readImage, readImageFromMemory and
// readExrChannels*). The readers take an Imf::IStream so that a file on disk and bytes in
// memory go through the same checks.
#pragma once

#include "image/image.h"

#include <OpenEXR/ImfIO.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace gbr::image_detail {

// An Imf::IStream over bytes in memory, which must outlive it. Reading past the end throws,
// as OpenEXR expects of a truncated file.
class MemoryIStream final : public Imf::IStream {
public:
    MemoryIStream(std::string_view bytes, const std::string& name);
    bool read(char c[], int n) override;
    std::uint64_t tellg() override { return position_; }
    void seekg(std::uint64_t position) override { position_ = position; }

private:
    std::string_view bytes_;
    std::uint64_t position_ = 0;
};

// Checks an EXR's headers (every part) before OpenEXR reads them, since OpenEXR 3.1 allocates
// from their values first: each attribute's declared size must fit in the file
// (`file_bytes` long), each part's data window and tile size must be within 1..16384 per
// side, and deep (non-image) data is refused. Leaves the stream at its start.
Result<void> checkExrHeader(Imf::IStream& stream, std::uint64_t file_bytes,
                            const std::string& name);

// `file_bytes` is the stream's length (the header's sizes are checked against it before
// OpenEXR allocates them); `name` starts every message.
Result<ImageRGBA> readExrRGBA(Imf::IStream& stream, std::uint64_t file_bytes,
                              const std::string& name);
Result<ChannelImage> readExrChannels(Imf::IStream& stream, std::uint64_t file_bytes,
                                     const std::string& name);
// readExrRGBA over the file at `path`, which OpenEXR reads in pieces (never whole).
Result<ImageRGBA> readExrRGBA(const std::filesystem::path& path);

}  // namespace gbr::image_detail
