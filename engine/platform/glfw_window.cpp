// The viewer's window through GLFW 3.3 (X11 on Debian; Xvfb in tests). GLFW needs a display
// even for hidden windows (PLATFORM.md), so without one this fails with ExitCode::NoContext.
// GLFW_INCLUDE_NONE keeps GLFW's GL header out: the loader's (gl/gl.h) is the only one.
#include "platform/window.h"

#include "gl/loader.h"

#ifdef GBR_WITH_GLFW
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#endif

#include <cmath>
#include <string>
#include <utility>

namespace gbr {

#ifndef GBR_WITH_GLFW
Result<std::unique_ptr<Window>> createGlfwWindow(const WindowOptions&) {
    return fail(ExitCode::NoContext, "gbr was built without GLFW (GBR_WITH_GLFW=OFF): no viewer window");
}
#else
namespace {

std::string g_last_error;  // GLFW reports errors through a callback, not return values

void onGlfwError(int code, const char* description) {
    g_last_error = std::string(description ? description : "unknown error") + " (GLFW error " +
                   std::to_string(code) + ")";
}

std::string takeGlfwError() {
    std::string e = g_last_error.empty() ? "no reason given" : g_last_error;
    g_last_error.clear();
    return e;
}

void* glfwLoad(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

Key keyOf(int key) {
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) return Key(int(Key::Digit1) + (key - GLFW_KEY_1));
    if (key >= GLFW_KEY_KP_1 && key <= GLFW_KEY_KP_9) return Key(int(Key::Digit1) + (key - GLFW_KEY_KP_1));
    if (key == GLFW_KEY_0 || key == GLFW_KEY_KP_0) return Key::Digit0;
    switch (key) {
        case GLFW_KEY_L: return Key::L;
        case GLFW_KEY_K: return Key::K;
        case GLFW_KEY_S: return Key::S;
        case GLFW_KEY_G: return Key::G;
        case GLFW_KEY_R: return Key::R;
        case GLFW_KEY_Q: return Key::Q;
        case GLFW_KEY_SPACE: return Key::Space;
        case GLFW_KEY_F12: return Key::F12;
        case GLFW_KEY_ESCAPE: return Key::Escape;
        default: return Key::Other;
    }
}

class GlfwWindow final : public Window {
public:
    explicit GlfwWindow(GLFWwindow* window) : window_(window) {
        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
            if (action == GLFW_PRESS || action == GLFW_REPEAT)
                self(w)->events_.push_back({.kind = InputEvent::Kind::KeyPress, .key = keyOf(key)});
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
            self(w)->events_.push_back({.kind = InputEvent::Kind::Scroll, .dy = dy});
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) { self(w)->cursorMoved(x, y); });
        glfwSetWindowRefreshCallback(window_, [](GLFWwindow* w) {
            self(w)->events_.push_back({.kind = InputEvent::Kind::Refresh});
        });
        glfwGetCursorPos(window_, &cursor_x_, &cursor_y_);
    }
    ~GlfwWindow() override {
        glfwDestroyWindow(window_);
        glfwTerminate();
    }

    std::string backendName() const override { return "glfw"; }
    bool closeRequested() const override { return glfwWindowShouldClose(window_) != 0; }
    std::vector<InputEvent> pollEvents() override {
        glfwPollEvents();
        return std::exchange(events_, {});
    }
    void waitEvents(double timeout_s) override { glfwWaitEventsTimeout(timeout_s); }
    PixelSize framebufferSize() const override {
        PixelSize s;
        glfwGetFramebufferSize(window_, &s.width, &s.height);
        return s;
    }
    void requestSize(int width, int height) override { glfwSetWindowSize(window_, width, height); }
    void setTitle(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }
    void swapBuffers() override { glfwSwapBuffers(window_); }

private:
    static GlfwWindow* self(GLFWwindow* w) { return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w)); }

    // Drags in framebuffer pixels: the cursor moves in screen coordinates, which high-DPI
    // screens scale.
    void cursorMoved(double x, double y) {
        int ww = 0, wh = 0, fw = 0, fh = 0;
        glfwGetWindowSize(window_, &ww, &wh);
        glfwGetFramebufferSize(window_, &fw, &fh);
        const double sx = ww > 0 ? double(fw) / ww : 1.0, sy = wh > 0 ? double(fh) / wh : 1.0;
        const double dx = (x - cursor_x_) * sx, dy = (y - cursor_y_) * sy;
        cursor_x_ = x;
        cursor_y_ = y;
        const MouseButton buttons[] = {MouseButton::Left, MouseButton::Right, MouseButton::Middle};
        const int glfw_buttons[] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE};
        for (int i = 0; i < 3; ++i)
            if (glfwGetMouseButton(window_, glfw_buttons[i]) == GLFW_PRESS) {
                events_.push_back({.kind = InputEvent::Kind::Drag, .button = buttons[i], .dx = dx, .dy = dy});
                return;
            }
    }

    GLFWwindow* window_;
    std::vector<InputEvent> events_;
    double cursor_x_ = 0.0, cursor_y_ = 0.0;
};

}  // namespace

Result<std::unique_ptr<Window>> createGlfwWindow(const WindowOptions& options) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        return fail(ExitCode::NoContext,
                    "no display for the viewer window: " + takeGlfwError() +
                        "; gbr view needs an X display (without a screen, run it under xvfb-run -a)");
    // GLX first (GLFW's default on X11), then EGL: both give 4.5 core under Xvfb.
    const struct {
        int api;
        const char* name;
    } apis[] = {{GLFW_NATIVE_CONTEXT_API, "native (GLX)"}, {GLFW_EGL_CONTEXT_API, "EGL"}};
    std::string tried;
    GLFWwindow* window = nullptr;
    for (const auto& api : apis) {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CONTEXT_CREATION_API, api.api);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);  // the display target is encoded already
        window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
        if (window) break;
        tried += std::string("\n  ") + api.name + ": " + takeGlfwError();
    }
    if (!window) {
        glfwTerminate();
        return fail(ExitCode::NoContext, "no OpenGL 4.5 core window could be made; tried:" + tried);
    }
    auto made = std::make_unique<GlfwWindow>(window);  // owns the window and GLFW from here
    glfwMakeContextCurrent(window);
    if (!loadGlFunctions(glfwLoad))
        return fail(ExitCode::NoContext, "could not load OpenGL 4.5 functions through GLFW");
    glfwSwapInterval(options.vsync ? 1 : 0);
    return std::unique_ptr<Window>(std::move(made));
}
#endif

}  // namespace gbr
