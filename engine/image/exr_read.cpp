// EXR reading. OpenEXR converts every stored type (HALF, FLOAT, UINT) to FLOAT on read; the
// data window becomes the image, with its top row first.
#include "image/exr_io.h"

#include "image/image_limits.h"
#include "util/printable.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStdIO.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTileDescription.h>
#include <Iex.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <memory>
#include <string_view>

namespace gbr {
namespace {

using image_detail::checkImageSize;

struct OpenedExr {
    std::unique_ptr<Imf::InputFile> file;
    Imath::Box2i window;
    int width = 0;
    int height = 0;
};

// Opens and checks the header; the size limit is enforced before any pixel is allocated.
Result<OpenedExr> openExr(Imf::IStream& stream, std::uint64_t file_bytes, const std::string& name) {
    if (auto ok = image_detail::checkExrHeader(stream, file_bytes, name); !ok)
        return std::unexpected(ok.error());
    OpenedExr exr;
    exr.file = std::make_unique<Imf::InputFile>(stream);
    exr.window = exr.file->header().dataWindow();
    const std::int64_t width = std::int64_t(exr.window.max.x) - exr.window.min.x + 1;
    const std::int64_t height = std::int64_t(exr.window.max.y) - exr.window.min.y + 1;
    if (auto ok = checkImageSize(name, width, height); !ok) return std::unexpected(ok.error());
    exr.width = int(width);
    exr.height = int(height);
    return exr;
}

// Scan lines OpenEXR stores per chunk (a tile's height for tiled files): reading whole chunks
// decodes each once. Only a hint for the band height below, never needed for correctness.
int linesPerChunk(const Imf::Header& header) {
    if (header.hasTileDescription()) return int(std::max(1u, header.tileDescription().ySize));
    switch (header.compression()) {
        case Imf::NO_COMPRESSION:
        case Imf::RLE_COMPRESSION:
        case Imf::ZIPS_COMPRESSION: return 1;
        case Imf::ZIP_COMPRESSION:
        case Imf::PXR24_COMPRESSION: return 16;
        case Imf::DWAB_COMPRESSION: return 256;
        default: return 32;  // PIZ, B44, B44A, DWAA
    }
}

// Rows for a band of about `band_bytes` of output, whole chunks where a chunk fits in that.
int bandRows(const OpenedExr& exr, std::size_t bytes_per_row, std::size_t band_bytes) {
    const int chunk = linesPerChunk(exr.file->header());
    int rows = int(std::clamp<std::size_t>(band_bytes / std::max<std::size_t>(bytes_per_row, 1), 1,
                                           std::size_t(exr.height)));
    if (rows >= chunk) rows -= rows % chunk;
    return rows;
}

// Reads the data window band by band, growing the destination only as rows are decoded:
// `band(first_row, rows)` makes room for rows [0, first_row + rows) and returns the frame
// buffer for the band. A file that claims a huge window but holds little data then fails
// after a small first band instead of first allocating the whole image (SPEC 11). Bands
// double from 256 KiB to 16 MiB, so a real image soon reads in large pieces.
template <class Band>
void readInBands(const OpenedExr& exr, std::size_t bytes_per_row, Band&& band) {
    constexpr std::size_t kFirstBandBytes = std::size_t(256) << 10;
    constexpr std::size_t kLargestBandBytes = std::size_t(16) << 20;
    std::size_t band_bytes = kFirstBandBytes;
    for (int row = 0; row < exr.height;) {
        const int rows = std::min(bandRows(exr, bytes_per_row, band_bytes), exr.height - row);
        exr.file->setFrameBuffer(band(row, rows));
        exr.file->readPixels(exr.window.min.y + row, exr.window.min.y + row + rows - 1);
        row += rows;
        band_bytes = std::min(2 * band_bytes, kLargestBandBytes);
    }
}

// Grows `values` to `size` elements, never reserving beyond `final_size`.
void growTo(std::vector<float>& values, std::size_t size, std::size_t final_size) {
    if (size > values.capacity())
        values.reserve(std::min(final_size, std::max(size, 2 * values.capacity())));
    values.resize(size);
}

// A FLOAT slice for channel `name` over the band [first_row, first_row + rows) of the data
// window, whose first pixel is at `band_start`; `fill` is stored where the file lacks the
// channel.
void addSlice(Imf::FrameBuffer& frame, const OpenedExr& exr, int first_row, int rows,
              const char* name, float* band_start, std::size_t x_stride_floats, float fill) {
    const std::size_t xs = x_stride_floats * sizeof(float);
    const Imath::Box2i band(Imath::V2i(exr.window.min.x, exr.window.min.y + first_row),
                            Imath::V2i(exr.window.max.x, exr.window.min.y + first_row + rows - 1));
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, band_start, band, xs,
                                        xs * std::size_t(exr.width), 1, 1, fill));
}

template <class F>
auto guarded(const std::string& name, F&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const std::bad_alloc&) {
        return runtimeError(name + ": out of memory while reading the EXR");
    } catch (const std::exception& e) {
        // OpenEXR's messages may quote bytes of the file.
        return badInput(name + ": cannot read the EXR: " + printable(e.what()));
    }
}

// The same reader over a file on disk (OpenEXR reads it in pieces, never whole).
template <class Reader>
auto fromFile(const std::filesystem::path& path, Reader&& reader) -> decltype(reader(
    std::declval<Imf::IStream&>(), std::uint64_t(), std::string())) {
    if (auto ok = image_detail::checkReadableFile(path); !ok) return std::unexpected(ok.error());
    const std::string name = path.string();
    std::error_code ec;
    const std::uint64_t bytes = std::filesystem::file_size(path, ec);
    if (ec) return badInput(name + ": cannot open: " + ec.message());
    std::unique_ptr<Imf::StdIFStream> stream;
    try {
        stream = std::make_unique<Imf::StdIFStream>(name.c_str());
    } catch (const std::exception& e) {
        return badInput(name + ": cannot open: " + printable(e.what()));
    }
    return reader(*stream, bytes, name);
}

}  // namespace

namespace image_detail {

MemoryIStream::MemoryIStream(std::string_view bytes, const std::string& name)
    : Imf::IStream(name.c_str()), bytes_(bytes) {}

bool MemoryIStream::read(char c[], int n) {
    if (n < 0 || position_ > bytes_.size() || std::uint64_t(n) > bytes_.size() - position_)
        throw Iex::InputExc("unexpected end of file (truncated EXR?)");
    std::memcpy(c, bytes_.data() + position_, std::size_t(n));
    position_ += std::uint64_t(n);
    return position_ < bytes_.size();
}

Result<ImageRGBA> readExrRGBA(Imf::IStream& stream, std::uint64_t file_bytes,
                              const std::string& name) {
    return guarded(name, [&]() -> Result<ImageRGBA> {
        auto exr = openExr(stream, file_bytes, name);
        if (!exr) return std::unexpected(exr.error());
        const Imf::ChannelList& list = exr->file->header().channels();
        const bool has_rgb = list.findChannel("R") || list.findChannel("G") ||
                             list.findChannel("B");
        const bool has_y = list.findChannel("Y") != nullptr;
        if (!has_rgb && !has_y)
            return badInput(name + ": has no R, G, B or Y channel to read as an image");
        ImageRGBA image{exr->width, exr->height, {}};
        const std::size_t row_floats = std::size_t(exr->width) * 4;
        const std::size_t total = row_floats * std::size_t(exr->height);
        readInBands(*exr, row_floats * sizeof(float), [&](int first_row, int rows) {
            growTo(image.pixels, row_floats * std::size_t(first_row + rows), total);
            float* base = image.pixels.data() + row_floats * std::size_t(first_row);
            Imf::FrameBuffer frame;
            const auto slice = [&](const char* channel, int offset, float fill) {
                addSlice(frame, *exr, first_row, rows, channel, base + offset, 4, fill);
            };
            if (has_rgb) {
                slice("R", 0, 0.0f);
                slice("G", 1, 0.0f);
                slice("B", 2, 0.0f);
            } else {
                slice("Y", 0, 0.0f);
            }
            slice("A", 3, 1.0f);
            return frame;
        });
        if (!has_rgb)  // a luminance-only file is grey
            for (std::size_t i = 0; i < image.pixels.size(); i += 4)
                image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
        return image;
    });
}

Result<ChannelImage> readExrChannels(Imf::IStream& stream, std::uint64_t file_bytes,
                                     const std::string& name) {
    return guarded(name, [&]() -> Result<ChannelImage> {
        auto exr = openExr(stream, file_bytes, name);
        if (!exr) return std::unexpected(exr.error());
        const Imf::Header& header = exr->file->header();
        ChannelImage image;
        image.width = exr->width;
        image.height = exr->height;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
                return badInput(name + ": channel " + it.name() +
                                " is subsampled, which gbr does not read");
            image.channels.push_back({it.name(), {}});
        }
        const std::size_t row = std::size_t(exr->width);
        const std::size_t total = row * std::size_t(exr->height);
        readInBands(*exr, row * image.channels.size() * sizeof(float), [&](int first_row, int rows) {
            Imf::FrameBuffer frame;
            for (ImageChannel& channel : image.channels) {
                growTo(channel.values, row * std::size_t(first_row + rows), total);
                addSlice(frame, *exr, first_row, rows, channel.name.c_str(),
                         channel.values.data() + row * std::size_t(first_row), 1, 0.0f);
            }
            return frame;
        });
        for (auto it = header.begin(); it != header.end(); ++it) {
            const Imf::Attribute& attribute = it.attribute();
            // "type" is OpenEXR's own part type ("scanlineimage"), not an attribute of ours.
            if (std::string_view(it.name()) == "type") continue;
            if (auto* s = dynamic_cast<const Imf::StringAttribute*>(&attribute)) {
                image.string_attributes[it.name()] = s->value();
            } else if (auto* m = dynamic_cast<const Imf::M44fAttribute*>(&attribute)) {
                const float* v = &m->value().x[0][0];
                image.matrix_attributes[it.name()] = std::vector<float>(v, v + 16);
            } else if (auto* d = dynamic_cast<const Imf::M44dAttribute*>(&attribute)) {
                const double* v = &d->value().x[0][0];
                image.matrix_attributes[it.name()] = std::vector<float>(v, v + 16);
            }
        }
        return image;
    });
}

}  // namespace image_detail

Result<ChannelImage> readExrChannels(const std::filesystem::path& path) {
    return fromFile(path, [](Imf::IStream& stream, std::uint64_t bytes, const std::string& name) {
        return image_detail::readExrChannels(stream, bytes, name);
    });
}

Result<ChannelImage> readExrChannelsFromMemory(std::string_view bytes, const std::string& name) {
    image_detail::MemoryIStream stream(bytes, name);
    return image_detail::readExrChannels(stream, bytes.size(), name);
}

Result<ImageRGBA> image_detail::readExrRGBA(const std::filesystem::path& path) {
    return fromFile(path, [](Imf::IStream& stream, std::uint64_t bytes, const std::string& name) {
        return readExrRGBA(stream, bytes, name);
    });
}

}  // namespace gbr
