#include "platform/gl_context.h"

namespace gbr {

std::vector<std::string> builtBackends() {
    std::vector<std::string> names;
#ifdef GBR_WITH_EGL
    names.push_back("egl-device");
    names.push_back("egl-surfaceless");
#endif
#ifdef GBR_WITH_OSMESA
    names.push_back("osmesa");
#endif
    return names;
}

Result<std::unique_ptr<GlContext>> createHeadlessContext(const ContextOptions& options,
                                                         std::vector<std::string>* attempts) {
    using Factory = Result<std::unique_ptr<GlContext>> (*)(bool);
    struct Candidate {
        const char* name;
        Factory create;
        bool egl;
    };
    const Candidate candidates[] = {
        {"egl-device", createEglDeviceContext, true},
        {"egl-surfaceless", createEglSurfacelessContext, true},
        {"osmesa", createOsMesaContext, false},
    };
    std::string tried;
    for (const Candidate& c : candidates) {
        if (options.backend == Backend::Egl && !c.egl) continue;
        if (options.backend == Backend::OsMesa && c.egl) continue;
        auto context = c.create(options.debug);
        const std::string line =
            std::string(c.name) + ": " + (context ? "ok" : context.error().message);
        if (attempts) attempts->push_back(line);
        if (context) return context;
        tried += "\n  " + line;
    }
    return fail(ExitCode::NoContext, "no OpenGL 4.5 core context could be made; tried:" + tried);
}

}  // namespace gbr
