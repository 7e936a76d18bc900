// Mesa's surfaceless EGL platform: no display server, no device enumeration needed.
#include "platform/egl_common.h"

#include <EGL/eglext.h>

namespace gbr {

Result<std::unique_ptr<GlContext>> createEglSurfacelessContext(bool debug) {
#ifndef GBR_WITH_EGL
    (void)debug;
    return fail(ExitCode::NoContext, "not built with EGL");
#else
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
        return fail(ExitCode::NoContext, "eglGetPlatformDisplayEXT is not available");
    EGLDisplay display =
        getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY)
        return fail(ExitCode::NoContext, "EGL_MESA_platform_surfaceless is not available");
    return createEglContextOnDisplay(display, debug, "egl-surfaceless");
#endif
}

}  // namespace gbr
