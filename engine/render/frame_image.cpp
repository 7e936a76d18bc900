#include "render/frame_image.h"

#include "image/channel_names.h"

namespace gbr {

ChannelImage frameChannels(const FrameReadback& frame) {
    ChannelImage out;
    out.width = frame.radiance.width;
    out.height = frame.radiance.height;
    const std::size_t n = std::size_t(out.width) * std::size_t(out.height);
    for (const char* name : {"R", "G", "B", "A"}) out.channels.push_back({name, std::vector<float>(n)});
    for (std::size_t p = 0; p < n; ++p)
        for (std::size_t c = 0; c < 4; ++c) out.channels[c].values[p] = frame.radiance.pixels[p * 4 + c];
    if (frame.object_ids.size() == n && frame.primitive_ids.size() == n) {
        out.channels.push_back({kObjectChannel, frame.object_ids});
        out.channels.push_back({kPrimitiveChannel, frame.primitive_ids});
    }
    return out;
}

}  // namespace gbr
