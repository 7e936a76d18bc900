// The headers nearly every test file includes, precompiled once for all of them when
// GBR_TEST_PCH is on (the `ci` preset; tests/CMakeLists.txt). Only external, stable headers:
// a change to gbr's own headers must not rebuild every test through this file, and each test
// file still includes what it uses, so it compiles the same with the option off.
#pragma once

#include <gtest/gtest.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>
