// What the two EGL backends share: making a 4.5 core context on an initialised display.
#pragma once

#include "platform/gl_context.h"

#include <EGL/egl.h>

#include <string>

namespace gbr {

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay display, EGLContext context, std::string name)
        : display_(display), context_(context), name_(std::move(name)) {}
    ~EglContext() override;
    std::string backendName() const override { return name_; }

private:
    EGLDisplay display_;
    EGLContext context_;
    std::string name_;
};

std::string eglErrorName(EGLint error);

// Initialises `display`, creates a config-less GL 4.5 core context, makes it current without
// a surface and loads GL. On failure the display is terminated and the reason returned.
Result<std::unique_ptr<GlContext>> createEglContextOnDisplay(EGLDisplay display, bool debug,
                                                             const std::string& name);

}  // namespace gbr
