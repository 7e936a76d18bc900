// The one way GL is included: glad 2's generated 4.5 core loader (built, never committed).
#pragma once

#include <glad/gl.h>
