// KHR_debug output: in debug builds every GL error and warning reaches stderr, naming the
// labelled object it concerns (GUIDE rule 6).
#pragma once

namespace gbr::gl {

// Installs the callback on the current context (synchronous, so the message comes with the
// call that caused it). Returns false when the context has no debug output.
bool enableDebugOutput();

// glGetError() drained into one string ("" when there was none): the release-build check
// after each frame.
const char* takeGlError();

}  // namespace gbr::gl
