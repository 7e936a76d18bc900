#include "scene/gltf_file.h"

#include "scene/gltf_extensions.h"
#include "scene/texture_io.h"
#include "util/printable.h"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstdint>
#include <cstring>
#include <new>

namespace gbr::gltf {
namespace {

// tinygltf's and nlohmann's messages, several lines each, as one line; what they quote from
// the file (names, uris) is made printable.
std::string oneLine(const std::string& text) {
    std::string out;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (!line.empty()) out += (out.empty() ? "" : "; ") + line;
        start = end + 1;
    }
    return printable(out);
}

std::uint32_t le32(std::string_view bytes, std::size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

// tinygltf checks the GLB header too, but with messages that name neither the field nor the
// sizes; this says which and how much.
Result<void> checkGlbHeader(const std::string& file, std::string_view bytes) {
    const auto bad = [&](const std::string& what) {
        return badInput(file + ": GLB header: " + what);
    };
    if (bytes.size() < 20)
        return bad("the file has " + std::to_string(bytes.size()) +
                   " bytes, fewer than a header and a chunk header (20)");
    if (const auto version = le32(bytes, 4); version != 2)
        return bad("version " + std::to_string(version) + ", only glTF 2 is supported");
    const std::uint64_t length = le32(bytes, 8);
    if (length > bytes.size())
        return bad("declares " + std::to_string(length) + " bytes but the file has " +
                   std::to_string(bytes.size()) + " (truncated file?)");
    const std::uint64_t json_length = le32(bytes, 12);
    if (le32(bytes, 16) != 0x4E4F534Au) return bad("the first chunk is not the JSON chunk");
    if (20 + json_length > length)
        return bad("JSON chunk of " + std::to_string(json_length) + " bytes runs past the end (" +
                   std::to_string(length) + " bytes)");
    return {};
}

// Parses the JSON (of a .gltf, or a GLB's JSON chunk) once up front: nlohmann's message says
// where the syntax breaks, tinygltf's does not.
Result<nlohmann::json> parseJson(const std::string& file, const char* what, const char* text,
                                 std::size_t size) {
    try {
        return nlohmann::json::parse(text, text + size);
    } catch (const nlohmann::json::exception& e) {
        std::string message = e.what();
        // "[json.exception.parse_error.101] parse error at line 3, column 1: ..." -> the message
        if (const auto pos = message.find("] "); pos != std::string::npos)
            message = message.substr(pos + 2);
        return badInput(file + ": " + what + ": " + oneLine(message));
    }
}

std::string percentDecoded(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

// Every problem with the files a glTF refers to, gathered so that one run reports them all
// (as scene files do, docs/cli.md): one "FILE: ELEMENT: problem" line each, up to kMaxProblems.
constexpr std::size_t kMaxProblems = 20;
struct FileProblems {
    std::vector<std::string> lines;
    void add(std::string line) { lines.push_back(std::move(line)); }
    Result<void> result(const std::string& file) const {
        if (lines.empty()) return {};
        std::string text;
        for (std::size_t i = 0; i < lines.size() && i < kMaxProblems; ++i) text += (i ? "\n" : "") + lines[i];
        if (lines.size() > kMaxProblems)
            text += "\n" + file + ": and " + std::to_string(lines.size() - kMaxProblems) + " more problems";
        return badInput(text);
    }
};

// " (tried PATH)" for a set that has places, else nothing.
std::string triedAt(const FileSet& files, const std::string& name) {
    const std::string where = files.tried(name);
    return where.empty() ? std::string() : " (tried " + printable(where) + ")";
}

// The images some texture names as its source: the ones a material can need (an image no
// texture uses is never decoded, so a missing one is not a problem).
std::vector<bool> referencedImages(const nlohmann::json& doc, std::size_t images) {
    std::vector<bool> used(images, false);
    if (!doc.is_object() || !doc.contains("textures") || !doc["textures"].is_array()) return used;
    for (const auto& t : doc["textures"])
        if (t.is_object() && t.contains("source") && t["source"].is_number_unsigned()) {
            const auto i = t["source"].get<std::uint64_t>();
            if (i < images) used[static_cast<std::size_t>(i)] = true;
        }
    return used;
}

// External buffers and the external images textures use, looked up before tinygltf reads
// anything, so that every missing one is named with the path tried. Returns whether a buffer
// is missing (tinygltf cannot go on without it); `missing_images[i]` marks images reported.
bool checkExternalFiles(const std::string& file, const nlohmann::json& doc, const FileSet& files,
                        FileProblems& problems, std::vector<bool>& missing_images) {
    bool buffer_missing = false;
    if (doc.is_object() && doc.contains("buffers") && doc["buffers"].is_array()) {
        const auto& buffers = doc["buffers"];
        for (std::size_t i = 0; i < buffers.size(); ++i) {
            const auto& b = buffers[i];
            if (!b.is_object() || !b.contains("uri") || !b["uri"].is_string()) continue;
            const std::string uri = b["uri"].get<std::string>();
            if (uri.starts_with("data:")) continue;
            const std::string element = file + ": buffers[" + std::to_string(i) + "]: ";
            const std::string name = percentDecoded(uri);
            const auto size = files.size(name);
            if (!size) {
                problems.add(element + "file '" + printable(uri) + "' not found" + triedAt(files, name));
                buffer_missing = true;
            } else if (b.contains("byteLength") && b["byteLength"].is_number_unsigned() &&
                       *size < b["byteLength"].get<std::uint64_t>()) {
                problems.add(element + "file '" + printable(uri) + "' has " + std::to_string(*size) +
                             " bytes, byteLength says " +
                             std::to_string(b["byteLength"].get<std::uint64_t>()) + triedAt(files, name));
                buffer_missing = true;
            }
        }
    }
    if (doc.is_object() && doc.contains("images") && doc["images"].is_array()) {
        const auto& images = doc["images"];
        const std::vector<bool> used = referencedImages(doc, images.size());
        missing_images.assign(images.size(), false);
        for (std::size_t i = 0; i < images.size(); ++i) {
            const auto& image = images[i];
            if (!used[i] || !image.is_object() || !image.contains("uri") || !image["uri"].is_string()) continue;
            const std::string uri = image["uri"].get<std::string>();
            if (uri.starts_with("data:")) continue;
            const std::string name = percentDecoded(uri);
            if (files.size(name)) continue;
            problems.add(file + ": images[" + std::to_string(i) + "]: image file '" + printable(uri) +
                         "' is missing" + triedAt(files, name));
            missing_images[i] = true;
        }
    }
    return buffer_missing;
}

// After tinygltf read the file (image bytes kept encoded): every image a texture uses must be
// there and have a header stb_image can decode, checked before any image is decoded.
void checkImageHeaders(const std::string& file, const tinygltf::Model& model, const FileSet& files,
                       const std::vector<bool>& missing_images, FileProblems& problems) {
    std::vector<bool> used(model.images.size(), false);
    for (const auto& t : model.textures)
        if (t.source >= 0 && static_cast<std::size_t>(t.source) < used.size()) used[static_cast<std::size_t>(t.source)] = true;
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        if (!used[i] || (i < missing_images.size() && missing_images[i])) continue;
        const auto& image = model.images[i];
        const bool external = !image.uri.empty() && !image.uri.starts_with("data:");
        const std::string element = file + ": images[" + std::to_string(i) + "]";
        const std::string tried = external ? triedAt(files, percentDecoded(image.uri)) : std::string();
        if (image.image.empty()) {
            // tinygltf reports success for an external image it could not read (PLATFORM.md).
            problems.add(element + ": image file '" + printable(image.uri) + "' is missing or unreadable" + tried);
            continue;
        }
        const std::string name = element + (external ? " ('" + printable(image.uri) + "')" : std::string());
        if (auto ok = checkTextureHeader(image.image.data(), image.image.size(), name); !ok)
            problems.add(ok.error().message + tried);
    }
}

// Keeps an image's encoded bytes instead of decoding every image up front: only referenced
// images are decoded, each once, by the material code. Images inside a buffer view are
// bounds-checked here because tinygltf 2.7 hands over buffer.data + byteOffset unchecked.
bool keepEncodedImage(tinygltf::Image* image, const int index, std::string* err, std::string*, int,
                      int, const unsigned char* bytes, int size, void* user) {
    const auto* model = static_cast<const tinygltf::Model*>(user);
    const std::string name = "images[" + std::to_string(index) + "]";
    if (image->bufferView >= 0) {
        const auto& bv = model->bufferViews[static_cast<std::size_t>(image->bufferView)];
        const auto& buffer = model->buffers[static_cast<std::size_t>(bv.buffer)];
        if (bv.byteLength > buffer.data.size() ||
            bv.byteOffset > buffer.data.size() - bv.byteLength) {
            if (err)
                *err += name + ": bufferViews[" + std::to_string(image->bufferView) +
                        "] lies outside buffers[" + std::to_string(bv.buffer) + "] (" +
                        std::to_string(buffer.data.size()) + " bytes)\n";
            return false;
        }
    }
    if (size <= 0) {
        if (err) *err += name + ": image data is empty\n";
        return false;
    }
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

// tinygltf's file-system callbacks, pointed at a FileSet. It asks for a uri as given and as
// "./uri" (the base folder we pass is empty); the FileSet resolves both to the same file.
bool fileExists(const std::string& name, void* files) {
    return static_cast<const FileSet*>(files)->size(name).has_value();
}

std::string expandNothing(const std::string& name, void*) { return name; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                   void* files) {
    auto bytes = static_cast<const FileSet*>(files)->read(name);
    if (!bytes) {
        if (err) *err += bytes.error().message;
        return false;
    }
    out->assign(bytes->begin(), bytes->end());
    return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "gbr never writes glTF files";
    return false;
}

}  // namespace

Result<void> readModel(std::string_view bytes, const std::string& file, const FileSet& files,
                       tinygltf::Model& model, std::vector<std::string>& warnings) {
    if (bytes.size() > kMaxGltfFileBytes)
        return badInput(file + ": file is larger than the limit of " +
                        std::to_string(kMaxGltfFileBytes >> 20) + " MiB");
    const bool glb = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    if (!glb && std::filesystem::path(file).extension() == ".glb")
        return badInput(file + ": GLB header: the file does not start with the magic 'glTF'");
    if (glb) {
        if (auto r = checkGlbHeader(file, bytes); !r) return r;
    }
    const std::size_t json_start = glb ? 20 : 0;
    const std::size_t json_size = glb ? le32(bytes, 12) : bytes.size();
    auto doc =
        parseJson(file, glb ? "GLB JSON chunk" : "JSON", bytes.data() + json_start, json_size);
    if (!doc) return std::unexpected(std::move(doc.error()));
    if (auto r = checkRequiredExtensions(file, *doc); !r) return r;
    FileProblems problems;
    std::vector<bool> missing_images;
    if (checkExternalFiles(file, *doc, files, problems, missing_images)) return problems.result(file);

    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&keepEncodedImage, &model);
    loader.SetFsCallbacks(tinygltf::FsCallbacks{&fileExists, &expandNothing, &readWholeFile,
                                                &refuseWrite,
                                                const_cast<void*>(static_cast<const void*>(&files))});
    std::string err, warn;
    const std::string base_dir;  // uris are resolved by `files`
    bool ok = false;
    try {
        ok = glb ? loader.LoadBinaryFromMemory(
                       &model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                       static_cast<unsigned int>(bytes.size()), base_dir)
                 : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                              static_cast<unsigned int>(bytes.size()), base_dir);
    } catch (const std::bad_alloc&) {
        return runtimeError(file + ": glTF: out of memory while parsing");
    } catch (const std::exception& e) {
        return badInput(file + ": glTF: " + oneLine(e.what()));
    }
    if (!ok) {
        // Our image callback's messages already start with their element.
        const char* prefix = err.starts_with("images[") ? ": " : ": glTF: ";
        problems.add(file + prefix +
                     (err.empty() ? std::string("tinygltf could not parse the file") : oneLine(err)));
        return problems.result(file);
    }
    checkImageHeaders(file, model, files, missing_images, problems);
    if (auto r = problems.result(file); !r) return r;
    // tinygltf also reports some tolerable defects (chunk padding) through `err`.
    if (!err.empty()) warnings.push_back(file + ": glTF: " + oneLine(err));
    if (!warn.empty()) warnings.push_back(file + ": glTF: " + oneLine(warn));
    return {};
}

}  // namespace gbr::gltf
