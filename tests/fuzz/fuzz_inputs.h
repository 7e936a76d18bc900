// One untrusted input through one loader, and the properties that must hold afterwards
// whatever the bytes were. Shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp) and by the
// unit test that replays every committed finding (tests/unit/test_fuzz_regressions.cpp).
//
// A loader may accept or refuse an input; the properties are about what it hands on:
// - a refusal is one Error whose message starts with the input's name ("FILE: ..."), has no
//   newline, and carries exit code 2 (bad input) or 1 (runtime, e.g. out of memory);
// - an accepted scene is safe for every consumer: indices in range, finite geometry, textures
//   whose byte count matches their size, limits of SPEC 11 respected.
// Memory errors, leaks and undefined behaviour are the sanitizers' part.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gbr::fuzz {

// Each returns a description of the first broken property, or nullopt.
std::optional<std::string> sceneJsonInput(std::string_view bytes);  // gbr-scene/1 text
std::optional<std::string> gltfInput(std::string_view bytes);       // .gltf bundle (below)
std::optional<std::string> glbInput(std::string_view bytes);        // .glb bytes
std::optional<std::string> imageInput(std::string_view bytes);      // PNG/JPEG/EXR bytes

// A .gltf and the files it names travel in one fuzz input as a bundle: the glTF JSON, then for
// each file a line "\n#gbr-file NAME\n" followed by its bytes (up to the next such line).
inline constexpr std::string_view kBundleFileMarker = "\n#gbr-file ";

// Runs `bytes` through the input named `kind` ("scene_json", "gltf", "glb", "image"); nullopt
// for an unknown kind is never returned: it is a violation.
std::optional<std::string> runInput(std::string_view kind, std::string_view bytes);

}  // namespace gbr::fuzz
