// EXR reading. OpenEXR converts every stored type (HALF, FLOAT, UINT) to FLOAT on read; the
// data window becomes the image, with its top row first.
#include "image/exr_io.h"

#include "image/image_limits.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>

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
Result<OpenedExr> openExr(const std::filesystem::path& path) {
    if (auto ok = image_detail::checkReadableFile(path); !ok) return std::unexpected(ok.error());
    OpenedExr exr;
    exr.file = std::make_unique<Imf::InputFile>(path.c_str());
    exr.window = exr.file->header().dataWindow();
    const std::int64_t width = std::int64_t(exr.window.max.x) - exr.window.min.x + 1;
    const std::int64_t height = std::int64_t(exr.window.max.y) - exr.window.min.y + 1;
    if (auto ok = checkImageSize(path, width, height); !ok) return std::unexpected(ok.error());
    exr.width = int(width);
    exr.height = int(height);
    return exr;
}

// Registers a FLOAT slice for `name` over `target` (width * height floats, top row first);
// `fill` is what OpenEXR stores where the file lacks the channel.
void addSlice(Imf::FrameBuffer& frame, const OpenedExr& exr, const char* name, float* target,
              std::size_t x_stride_floats, float fill) {
    const std::size_t xs = x_stride_floats * sizeof(float);
    frame.insert(name, Imf::Slice::Make(Imf::FLOAT, target, exr.window, xs,
                                        xs * std::size_t(exr.width), 1, 1, fill));
}

template <class F>
auto guarded(const std::filesystem::path& path, F&& body) -> decltype(body()) {
    try {
        return body();
    } catch (const std::exception& e) {
        return badInput(path.string() + ": cannot read the EXR: " + e.what());
    }
}

}  // namespace

namespace image_detail {

Result<ImageRGBA> readExrRGBA(const std::filesystem::path& path) {
    return guarded(path, [&]() -> Result<ImageRGBA> {
        auto exr = openExr(path);
        if (!exr) return std::unexpected(exr.error());
        const Imf::ChannelList& list = exr->file->header().channels();
        const bool has_rgb = list.findChannel("R") || list.findChannel("G") ||
                             list.findChannel("B");
        const bool has_y = list.findChannel("Y") != nullptr;
        if (!has_rgb && !has_y)
            return badInput(path.string() + ": has no R, G, B or Y channel to read as an image");
        ImageRGBA image{exr->width, exr->height,
                        std::vector<float>(std::size_t(exr->width) * exr->height * 4)};
        Imf::FrameBuffer frame;
        float* base = image.pixels.data();
        if (has_rgb) {
            addSlice(frame, *exr, "R", base + 0, 4, 0.0f);
            addSlice(frame, *exr, "G", base + 1, 4, 0.0f);
            addSlice(frame, *exr, "B", base + 2, 4, 0.0f);
        } else {
            addSlice(frame, *exr, "Y", base + 0, 4, 0.0f);
        }
        addSlice(frame, *exr, "A", base + 3, 4, 1.0f);
        exr->file->setFrameBuffer(frame);
        exr->file->readPixels(exr->window.min.y, exr->window.max.y);
        if (!has_rgb)  // a luminance-only file is grey
            for (std::size_t i = 0; i < image.pixels.size(); i += 4)
                image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
        return image;
    });
}

}  // namespace image_detail

Result<ChannelImage> readExrChannels(const std::filesystem::path& path) {
    return guarded(path, [&]() -> Result<ChannelImage> {
        auto exr = openExr(path);
        if (!exr) return std::unexpected(exr.error());
        const Imf::Header& header = exr->file->header();
        ChannelImage image;
        image.width = exr->width;
        image.height = exr->height;
        const std::size_t count = std::size_t(exr->width) * exr->height;
        for (auto it = header.channels().begin(); it != header.channels().end(); ++it) {
            if (it.channel().xSampling != 1 || it.channel().ySampling != 1)
                return badInput(path.string() + ": channel " + it.name() +
                                " is subsampled, which gbr does not read");
            image.channels.push_back({it.name(), std::vector<float>(count)});
        }
        Imf::FrameBuffer frame;
        for (ImageChannel& channel : image.channels)
            addSlice(frame, *exr, channel.name.c_str(), channel.values.data(), 1, 0.0f);
        exr->file->setFrameBuffer(frame);
        exr->file->readPixels(exr->window.min.y, exr->window.max.y);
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

}  // namespace gbr
