// A window with a current OpenGL 4.5 core context (gbr view; the context is the window's
// default framebuffer plus whatever the renderer makes). Input arrives as plain events so
// that nothing above engine/platform/ includes a windowing library. The GLFW implementation
// is glfw_window.cpp.
#pragma once

#include "platform/gl_context.h"
#include "util/error.h"

#include <memory>
#include <string>
#include <vector>

namespace gbr {

// The keys the viewer binds (docs/viewer.md); everything else arrives as Key::Other.
// Digit0 follows Digit9, as its view (the tenth) follows the ninth.
enum class Key { Other, Digit1, Digit2, Digit3, Digit4, Digit5, Digit6, Digit7, Digit8, Digit9, Digit0,
                 L, K, S, G, R, Q, Space, F12, Escape };

enum class MouseButton { Left, Right, Middle };

struct InputEvent {
    // Refresh: the window system lost what the window showed (uncovered, resized) and asks
    // for the frame again.
    enum class Kind { KeyPress, Drag, Scroll, Refresh };
    Kind kind = Kind::KeyPress;
    Key key = Key::Other;                    // KeyPress (repeats included)
    MouseButton button = MouseButton::Left;  // Drag: the button held
    double dx = 0.0, dy = 0.0;               // Drag: cursor motion in framebuffer pixels, y down;
                                             // Scroll: wheel steps (dy > 0: away from the user)
};

struct PixelSize {
    int width = 0;
    int height = 0;
};

struct WindowOptions {
    int width = 960;   // the window's size in screen coordinates
    int height = 540;
    std::string title = "gbr view";
    bool debug = false;  // a debug context (KHR_debug output)
    bool vsync = true;
};

class Window : public GlContext {
public:
    // The user asked to close it (the close button; the viewer maps Escape and Q itself).
    virtual bool closeRequested() const = 0;
    // The input since the last call.
    virtual std::vector<InputEvent> pollEvents() = 0;
    // Sleeps until input arrives or `timeout_s` passes (a minimised window renders nothing).
    virtual void waitEvents(double timeout_s) = 0;
    // The default framebuffer's size in pixels, which on high-DPI screens is not the
    // window's size in screen coordinates; asked from the window system each call.
    virtual PixelSize framebufferSize() const = 0;
    // Asks for a new window size in screen coordinates (tests resize between frames).
    virtual void requestSize(int width, int height) = 0;
    virtual void setTitle(const std::string& title) = 0;
    virtual void swapBuffers() = 0;
};

// A window with a 4.5 core context made current and the GL loader initialised. Without a
// display (or a GL 4.5 visual): ExitCode::NoContext with a message naming the reason.
Result<std::unique_ptr<Window>> createGlfwWindow(const WindowOptions& options);

}  // namespace gbr
