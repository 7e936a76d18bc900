#include "gl/loader.h"

#include "gl/gl.h"

namespace gbr {

namespace {
GlProcLoader g_loader = nullptr;
GLADapiproc loadThroughCurrent(const char* name) {
    return reinterpret_cast<GLADapiproc>(g_loader(name));
}
}  // namespace

bool loadGlFunctions(GlProcLoader loader) {
    g_loader = loader;
    const int version = gladLoadGL(loadThroughCurrent);
    return version != 0 && GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) >= 45;
}

}  // namespace gbr
