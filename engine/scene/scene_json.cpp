// gbr-scene/1: parsing the text and assembling the sections (SPEC 2).
#include "scene/scene_json_sections.h"

#include <set>
#include <string>
#include <vector>

namespace gbr {
namespace {

using scene_json::Json;
using scene_json::Node;

// nlohmann reports a byte offset; users want line and column.
std::string lineAndColumn(std::string_view text, std::size_t byte) {
    byte = std::min(byte, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte; ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error while
// parsing object - unexpected '}'" -> "syntax error while parsing object - unexpected '}'".
std::string syntaxProblem(const std::string& what) {
    const auto column = what.find("column ");
    const auto colon = what.find(": ", column == std::string::npos ? 0 : column);
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

// nlohmann keeps the last of two equal keys; like an unknown key, that would silently drop
// what the user wrote, so the parse callback tracks each object's keys and paths. It also
// bounds the nesting depth.
class StructureCheck {
public:
    struct Found {
        std::string path;
    };

    struct TooDeep {};

    // Throws Found at the first duplicate; called by the parser for every event.
    bool operator()(int depth, nlohmann::detail::parse_event_t event, Json& parsed) {
        using Event = nlohmann::detail::parse_event_t;
        switch (event) {
        case Event::object_start:
        case Event::array_start:
            if (depth >= kMaxDepth) throw TooDeep{};
            frames_.push_back({event == Event::array_start, 0, {}, {}, pathOfNextValue()});
            break;
        case Event::key: {
            Frame& frame = frames_.back();
            frame.key = parsed.get<std::string>();
            if (!frame.keys.insert(frame.key).second)
                throw Found{scene_json::memberPath(frame.path, frame.key)};
            break;
        }
        case Event::object_end:
        case Event::array_end:
            frames_.pop_back();
            finishValue();
            break;
        case Event::value: finishValue(); break;
        }
        return true;
    }

    // The format nests 5 levels deep; a limit keeps "[[[[..." from exhausting memory.
    static constexpr int kMaxDepth = 64;

private:
    struct Frame {
        bool is_array;
        std::size_t index;
        std::string key;
        std::set<std::string> keys;
        std::string path;
    };

    std::string pathOfNextValue() const {
        if (frames_.empty()) return "";
        const Frame& parent = frames_.back();
        if (parent.is_array) return parent.path + "[" + std::to_string(parent.index) + "]";
        return scene_json::memberPath(parent.path, parent.key);
    }
    void finishValue() {
        if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    }

    std::vector<Frame> frames_;
};

Result<Json> parseJsonText(std::string_view text, const std::string& source_name) {
    // Exceptions are how nlohmann reports syntax errors; they end here, never escaping.
    try {
        return Json::parse(text.begin(), text.end(), StructureCheck{});
    } catch (const StructureCheck::Found& duplicate) {
        return badInput(source_name + ": " + duplicate.path + ": duplicate key (the first value "
                        "would be silently replaced)");
    } catch (const StructureCheck::TooDeep&) {
        return badInput(source_name + ": invalid JSON: nested deeper than " +
                        std::to_string(StructureCheck::kMaxDepth) + " levels");
    } catch (const Json::parse_error& e) {
        return badInput(source_name + ": " + lineAndColumn(text, e.byte) +
                        ": invalid JSON: " + syntaxProblem(e.what()));
    } catch (const Json::exception& e) {
        // e.g. out_of_range.406 "number overflow parsing '1e999'": drop the "[json...] " tag.
        const std::string what = e.what();
        const auto tag_end = what.find("] ");
        return badInput(source_name + ": invalid JSON: " +
                        (tag_end == std::string::npos ? what : what.substr(tag_end + 2)));
    }
}

Material defaultMaterial() {
    Material material;
    material.name = "default";
    return material;
}

}  // namespace

Result<Scene> parseSceneJson(std::string_view text, const std::string& source_name,
                             const std::filesystem::path& base_dir, const LoadOptions& options) {
    using namespace scene_json;
    GBR_TRY_ASSIGN(const Json json, parseJsonText(text, source_name));
    const Node root(json, "", source_name);
    if (!json.is_object())
        return badInput(source_name + ": expected a JSON object at the top level, got " +
                        describeType(json));
    ProblemList problems(source_name);
    // A stray top-level key is reported, and the sections that are there are still read.
    problems.check(checkObject(root, {"format", "image", "camera", "ambient", "materials", "lights", "objects", "animation"}));

    // Without the right format nothing else can be trusted to mean what it says: stop here.
    const auto format_node = root.require("format");
    auto format = format_node ? readString(*format_node) : Result<std::string>(std::unexpected(format_node.error()));
    if (format && *format != "gbr-scene/1")
        format = format_node->error("unsupported format '" + *format + "' (expected gbr-scene/1)");
    if (!problems.check(format)) return std::unexpected(problems.error());

    Scene scene;
    scene.source = source_name;
    scene.materials.push_back(defaultMaterial());
    const ParseContext context{source_name, base_dir, options};

    if (auto image = root.find("image")) problems.check(readImage(*image, scene.image));
    if (auto camera = root.find("camera")) problems.check(readCamera(*camera, scene.camera));
    if (auto animation = root.find("animation")) problems.check(readAnimation(*animation, scene));
    if (auto ambient = root.find("ambient")) {
        auto value = readVec3(*ambient, atLeast(0.0));
        if (problems.check(value)) scene.ambient = *value;
    }
    MaterialIndex materials{{"default", 0}};
    if (auto materials_node = root.find("materials"))
        materials = readMaterials(*materials_node, context, scene, problems);
    if (auto lights = root.find("lights")) readLights(*lights, scene, problems);
    if (auto objects = root.find("objects")) readObjects(*objects, context, materials, scene, problems);
    if (!problems.empty()) return std::unexpected(problems.error());

    // Legal, but nearly always a mistake: only emission and the background would show.
    if (scene.lights.empty() && scene.ambient == glm::dvec3(0.0))
        scene.warnings.push_back(source_name + ": the scene has no lights and no ambient: "
                                 "only emissive surfaces and the background will show");
    return scene;
}

}  // namespace gbr
