// --shadows scene|on|off (SPEC 1, 4.5): which lights cast shadows, applied to a loaded scene.
// `scene` keeps each light's `shadow` key (glTF lights have none: they cast no shadow), `on`
// makes every light of a kind that can cast do so (keeping the map settings a light gives,
// the defaults otherwise), `off` none. Generators' prototypes follow too, so the lights a
// benchmark regenerates at another count keep the choice.
#pragma once

#include "scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gbr {

enum class ShadowMode { Scene, On, Off };

std::optional<ShadowMode> shadowModeFromName(std::string_view name);  // "scene", "on", "off"
void applyShadowMode(Scene& scene, ShadowMode mode);

// Indices into Scene::lights of the lights that cast shadows, in order.
std::vector<std::size_t> shadowCastingLights(const Scene& scene);

// "light 2", "lights 0, 2 and 5", "lights 0, 1, ..., 7 and 2 more" (the first eight named):
// how --explain and the warnings name lights; "" for none.
std::string namedLights(const std::vector<std::size_t>& lights);

}  // namespace gbr
