// EGL device platform: the GPU's EGL device on GPU machines, Mesa's software device elsewhere.
#include "platform/egl_common.h"

#include <EGL/eglext.h>

#include <string>

namespace gbr {

Result<std::unique_ptr<GlContext>> createEglDeviceContext(bool debug) {
#ifndef GBR_WITH_EGL
    (void)debug;
    return fail(ExitCode::NoContext, "not built with EGL");
#else
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
        eglGetProcAddress("eglQueryDevicesEXT"));
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!queryDevices || !getPlatformDisplay)
        return fail(ExitCode::NoContext, "EGL_EXT_device_enumeration is not available");
    constexpr EGLint kMaxDevices = 16;
    EGLDeviceEXT devices[kMaxDevices];
    EGLint count = 0;
    if (!queryDevices(kMaxDevices, devices, &count) || count == 0)
        return fail(ExitCode::NoContext, "no EGL device found");
    std::string reasons;
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display == EGL_NO_DISPLAY) {
            reasons += " device " + std::to_string(i) + ": no display;";
            continue;
        }
        auto context = createEglContextOnDisplay(display, debug, "egl-device");
        if (context) return context;
        reasons += " device " + std::to_string(i) + ": " + context.error().message + ";";
    }
    return fail(ExitCode::NoContext, std::to_string(count) + " device(s), none usable:" + reasons);
#endif
}

}  // namespace gbr
