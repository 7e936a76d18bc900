// OSMesa: Mesa's off-screen library, the fallback when EGL is missing or broken.
// <GL/osmesa.h> declares the legacy gl* prototypes, so this file never includes the loader's
// header; it hands OSMesaGetProcAddress to the loader through gl/loader.h.
#include "platform/gl_context.h"

#include "gl/loader.h"

#ifdef GBR_WITH_OSMESA
#include <GL/osmesa.h>
#endif

#include <vector>

namespace gbr {

#ifdef GBR_WITH_OSMESA
namespace {

class OsMesaContext final : public GlContext {
public:
    explicit OsMesaContext(OSMesaContext context) : context_(context), pixel_(4, 0) {}
    ~OsMesaContext() override { OSMesaDestroyContext(context_); }
    std::string backendName() const override { return "osmesa"; }
    bool makeCurrent() {
        // OSMesa needs a colour buffer to be current; gbr renders into FBOs, so 1x1 is enough.
        return OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1);
    }

private:
    OSMesaContext context_;
    std::vector<unsigned char> pixel_;
};

void* osmesaLoad(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

}  // namespace
#endif

Result<std::unique_ptr<GlContext>> createOsMesaContext(bool debug) {
#ifndef GBR_WITH_OSMESA
    (void)debug;
    return fail(ExitCode::NoContext, "not built with OSMesa");
#else
    (void)debug;  // OSMesa has no debug-context attribute; KHR_debug output works regardless
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    OSMesaContext raw = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!raw) return fail(ExitCode::NoContext, "OSMesaCreateContextAttribs refused a 4.5 core context");
    auto context = std::make_unique<OsMesaContext>(raw);
    if (!context->makeCurrent()) return fail(ExitCode::NoContext, "OSMesaMakeCurrent failed");
    if (!loadGlFunctions(osmesaLoad))
        return fail(ExitCode::NoContext, "could not load OpenGL 4.5 functions through OSMesa");
    return std::unique_ptr<GlContext>(std::move(context));
#endif
}

}  // namespace gbr
