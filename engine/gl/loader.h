// Initialises the GL function pointers for the current context. Kept free of GL headers so
// that platform files which must include their own GL headers (OSMesa) can call it.
#pragma once

namespace gbr {

using GlProcLoader = void* (*)(const char* name);

// True when a 4.5 core context is current and every 4.5 function was found.
bool loadGlFunctions(GlProcLoader loader);

}  // namespace gbr
