// A current OpenGL 4.5 core context, however it was made (GUIDE rule 3: each platform's
// context is one file in this folder). The GL loader is initialised when creation succeeds.
#pragma once

#include "util/error.h"

#include <memory>
#include <string>
#include <vector>

namespace gbr {

enum class Backend { Auto, Egl, OsMesa };

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // "egl-device", "egl-surfaceless", "osmesa", "glfw"
    virtual std::string backendName() const = 0;
};

struct ContextOptions {
    Backend backend = Backend::Auto;
    bool debug = false;  // ask for a debug context (KHR_debug output)
};

// Tries, in order, EGL device, EGL surfaceless, OSMesa (restricted by options.backend).
// On failure: ExitCode::NoContext and a message listing every backend tried and why it failed.
// `attempts`, when given, receives one line per backend tried (for --verbose).
Result<std::unique_ptr<GlContext>> createHeadlessContext(const ContextOptions& options,
                                                         std::vector<std::string>* attempts);

// Per-backend constructors (each in its own file). They leave the context current and the
// GL loader initialised, or return why they could not.
Result<std::unique_ptr<GlContext>> createEglDeviceContext(bool debug);
Result<std::unique_ptr<GlContext>> createEglSurfacelessContext(bool debug);
Result<std::unique_ptr<GlContext>> createOsMesaContext(bool debug);

std::vector<std::string> builtBackends();  // for --version

}  // namespace gbr
