#include "platform/egl_common.h"

#include "gl/loader.h"

#include <EGL/eglext.h>

#include <cstring>

namespace gbr {

EglContext::~EglContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

std::string eglErrorName(EGLint error) {
    switch (error) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return "EGL error " + std::to_string(error);
    }
}

static bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

static void* eglLoad(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

Result<std::unique_ptr<GlContext>> createEglContextOnDisplay(EGLDisplay display, bool debug,
                                                             const std::string& name) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor))
        return fail(ExitCode::NoContext, "eglInitialize failed: " + eglErrorName(eglGetError()));
    auto failAndTerminate = [&](const std::string& why) {
        eglTerminate(display);
        return fail(ExitCode::NoContext, why);
    };
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
        return failAndTerminate("display lacks EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API))
        return failAndTerminate("eglBindAPI(EGL_OPENGL_API) failed: " + eglErrorName(eglGetError()));

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
        // Drivers without config-less contexts get any config that supports desktop GL.
        const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(display, wanted, &config, 1, &count) || count == 0)
            return failAndTerminate("no EGL config supports OpenGL");
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
        EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
    if (context == EGL_NO_CONTEXT)
        return failAndTerminate("no OpenGL 4.5 core context: " + eglErrorName(eglGetError()));
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        eglDestroyContext(display, context);
        return failAndTerminate("eglMakeCurrent failed: " + eglErrorName(eglGetError()));
    }
    auto result = std::make_unique<EglContext>(display, context, name);
    if (!loadGlFunctions(eglLoad))
        return fail(ExitCode::NoContext, "could not load OpenGL 4.5 functions through EGL");
    return result;
}

}  // namespace gbr
