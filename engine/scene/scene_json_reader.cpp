#include "scene/scene_json_reader.h"

#include "util/printable.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

namespace gbr::scene_json {
namespace {

bool isPlainKey(std::string_view key) {
    return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
    });
}

char lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

std::string lowered(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = lower(c);
    return out;
}

// Levenshtein distance, ignoring case (a capital is a slip, not a different word).
std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitute = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitute});
        }
    }
    return row[b.size()];
}

std::string joinKeys(std::span<const std::string_view> keys) {
    std::string joined;
    for (std::string_view key : keys) {
        if (!joined.empty()) joined += ", ";
        joined += key;
    }
    return joined;
}

}  // namespace

std::string_view nearestName(std::string_view given, std::span<const std::string_view> candidates) {
    const std::string key = lowered(given);
    // 1. The same name in another case ("Sphere").
    for (std::string_view candidate : candidates)
        if (lowered(candidate) == key) return candidate;
    // 2. A part of a name, or a name with something added ("fov" for "fov_y_deg",
    //    "intensity_rgb" for "intensity"): the closest such one. Three letters at least, so
    //    that "a" does not match every name with an a in it.
    constexpr std::size_t kMinPart = 3;
    std::string_view nearest;
    std::size_t best = std::string_view::npos;
    for (std::string_view candidate : candidates) {
        const std::string name = lowered(candidate);
        const bool part = (key.size() >= kMinPart && name.find(key) != std::string::npos) ||
                          (name.size() >= kMinPart && key.find(name) != std::string::npos);
        const std::size_t distance = editDistance(key, name);
        if (part && distance < best) best = distance, nearest = candidate;
    }
    if (!nearest.empty()) return nearest;
    // 3. A typo: within a third of the name's letters.
    best = key.size() / 3 + 2;
    for (std::string_view candidate : candidates) {
        const std::size_t distance = editDistance(key, candidate);
        if (distance < best) best = distance, nearest = candidate;
    }
    return nearest;
}

std::string didYouMean(std::string_view nearest) {
    return nearest.empty() ? std::string() : " (did you mean '" + std::string(nearest) + "'?)";
}

void ProblemList::add(const Error& error) {
    if (reported_.size() < kMaxReported) reported_.push_back(error);
    ++count_;
}

Error ProblemList::error() const {
    Error joined{reported_.empty() ? ExitCode::BadInput : reported_.front().code, {}};
    for (const Error& e : reported_) {
        if (!joined.message.empty()) joined.message += '\n';
        joined.message += e.message;
    }
    if (count_ > reported_.size())
        joined.message += "\n" + *file_ + ": and " + std::to_string(count_ - reported_.size()) +
                          " more problems";
    return joined;
}

std::optional<Node> Node::find(std::string_view key) const {
    if (!value_->is_object()) return std::nullopt;
    auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return Node(*it, childPath(key), *file_);
}

Result<Node> Node::require(std::string_view key) const {
    if (auto child = find(key)) return *child;
    return errorAt(*file_, childPath(key), "required key is missing");
}

Node Node::element(std::size_t index) const {
    return Node((*value_)[index], path_ + "[" + std::to_string(index) + "]", *file_);
}

std::string Node::childPath(std::string_view key) const { return memberPath(path_, key); }

std::string memberPath(const std::string& path, std::string_view key) {
    // Keys that are not plain identifiers (material names with spaces or dots) are quoted,
    // so the path stays unambiguous.
    if (!isPlainKey(key)) return path + "[" + Json(std::string(key)).dump() + "]";
    if (path.empty()) return std::string(key);
    return path + "." + std::string(key);
}

std::unexpected<Error> Node::error(std::string_view problem) const {
    return errorAt(*file_, path_, problem);
}

std::unexpected<Error> errorAt(const std::string& file, const std::string& path,
                               std::string_view problem) {
    std::string message = file + ": ";
    if (!path.empty()) message += path + ": ";
    // Problems quote the file's strings (a model name, a path), which may hold a newline.
    message += printable(problem);
    return badInput(std::move(message));
}

std::string describeType(const Json& value) {
    switch (value.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "object";
    case Json::value_t::array: return "array";
    case Json::value_t::string: return "string";
    case Json::value_t::boolean: return "boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "number";
    default: return "invalid value";
    }
}

std::string formatNumber(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

std::string formatVec3(const glm::dvec3& value) {
    // Appended piecewise: "[" + std::string&& trips a GCC 12 -Wrestrict false positive.
    std::string text = "[";
    text += formatNumber(value.x);
    text += ", ";
    text += formatNumber(value.y);
    text += ", ";
    text += formatNumber(value.z);
    text += "]";
    return text;
}

Result<void> checkObject(const Node& node, std::initializer_list<std::string_view> allowed) {
    return checkObject(node, std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

Result<void> checkObject(const Node& node, std::span<const std::string_view> allowed) {
    if (!node.json().is_object())
        return node.error("expected an object, got " + describeType(node.json()));
    for (const auto& [key, value] : node.json().items()) {
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        const std::string_view nearest = nearestName(key, allowed);
        const std::string problem = "unknown key" + (nearest.empty() ? " (expected one of: " + joinKeys(allowed) + ")"
                                                                     : didYouMean(nearest));
        return errorAt(node.file(), node.childPath(key), problem);
    }
    return {};
}

Result<void> checkArray(const Node& node) {
    if (!node.json().is_array())
        return node.error("expected an array, got " + describeType(node.json()));
    return {};
}

bool Interval::contains(double value) const {
    if (min && (min_open ? !(value > *min) : !(value >= *min))) return false;
    if (max && (max_open ? !(value < *max) : !(value <= *max))) return false;
    return true;
}

std::string Interval::describe() const {
    if (min && max)
        return std::string("in ") + (min_open ? "(" : "[") + formatNumber(*min) + ", " +
               formatNumber(*max) + (max_open ? ")" : "]");
    if (min) return (min_open ? "> " : ">= ") + formatNumber(*min);
    if (max) return (max_open ? "< " : "<= ") + formatNumber(*max);
    return "any number";
}

Result<double> readNumber(const Node& node) {
    if (!node.json().is_number())
        return node.error("expected a number, got " + describeType(node.json()));
    const double value = node.json().get<double>();
    // JSON has no NaN or Inf literals, but 1e999 overflows to Inf when parsed.
    if (!std::isfinite(value)) return node.error("number is not finite");
    return value;
}

Result<double> readNumber(const Node& node, const Interval& interval) {
    GBR_TRY_ASSIGN(const double value, readNumber(node));
    if (!interval.contains(value))
        return node.error("must be " + interval.describe() + ", got " + formatNumber(value));
    return value;
}

Result<long long> readInteger(const Node& node, long long min, long long max) {
    const auto outOfRange = [&](const std::string& got) {
        return node.error("must be an integer in " + std::to_string(min) + ".." +
                          std::to_string(max) + ", got " + got);
    };
    if (node.json().is_number_integer() && !node.json().is_number_unsigned()) {
        const auto value = node.json().get<long long>();
        if (value < min || value > max) return outOfRange(std::to_string(value));
        return value;
    }
    if (node.json().is_number_unsigned()) {
        const auto value = node.json().get<unsigned long long>();
        // Non-negative literals parse as unsigned, so the lower bound is checked here too.
        if (max < 0 || value > static_cast<unsigned long long>(max) ||
            (min > 0 && value < static_cast<unsigned long long>(min)))
            return outOfRange(std::to_string(value));
        return static_cast<long long>(value);
    }
    GBR_TRY_ASSIGN(const double value, readNumber(node));
    if (value != std::floor(value)) return outOfRange(formatNumber(value));
    if (value < double(min) || value > double(max)) return outOfRange(formatNumber(value));
    return static_cast<long long>(value);
}

Result<bool> readBool(const Node& node) {
    if (!node.json().is_boolean())
        return node.error("expected true or false, got " + describeType(node.json()));
    return node.json().get<bool>();
}

Result<std::string> readString(const Node& node) {
    if (!node.json().is_string())
        return node.error("expected a string, got " + describeType(node.json()));
    return node.json().get<std::string>();
}

Result<glm::dvec3> readVec3(const Node& node) {
    if (!node.json().is_array() || node.json().size() != 3) {
        const std::string got = node.json().is_array()
                                    ? "an array of " + std::to_string(node.json().size())
                                    : describeType(node.json());
        return node.error("expected an array of 3 numbers, got " + got);
    }
    glm::dvec3 value;
    for (int i = 0; i < 3; ++i) {
        GBR_TRY_ASSIGN(value[i], readNumber(node.element(std::size_t(i))));
    }
    return value;
}

Result<glm::dvec3> readVec3(const Node& node, const Interval& interval) {
    GBR_TRY_ASSIGN(const glm::dvec3 value, readVec3(node));
    for (int i = 0; i < 3; ++i) {
        if (!interval.contains(value[i]))
            return node.error("components must be " + interval.describe() + ", got " +
                              formatVec3(value));
    }
    return value;
}

Result<glm::dvec3> readDirection(const Node& node) {
    GBR_TRY_ASSIGN(const glm::dvec3 value, readVec3(node));
    // Divide by the largest component first, so neither 1e-300 nor 1e300 under- or
    // overflows on its way to unit length.
    const double largest = std::max({std::abs(value.x), std::abs(value.y), std::abs(value.z)});
    if (largest == 0.0) return node.error("direction must be nonzero");
    return glm::normalize(value / largest);
}

Result<std::uint64_t> readSeed(const Node& node) {
    if (node.json().is_number_unsigned()) return node.json().get<std::uint64_t>();
    const auto problem = [&](const std::string& got) {
        return node.error("must be an integer in 0..18446744073709551615, got " + got);
    };
    if (node.json().is_number_integer()) return problem(std::to_string(node.json().get<long long>()));
    GBR_TRY_ASSIGN(const double seed, readNumber(node));
    // Integral doubles are exact only up to 2^53; beyond that the seed would silently change.
    if (seed != std::floor(seed) || seed < 0.0) return problem(formatNumber(seed));
    if (seed > 0x1.0p53) return node.error("seeds above 2^53 must be written as integers, not decimals");
    return static_cast<std::uint64_t>(seed);
}

}  // namespace gbr::scene_json
