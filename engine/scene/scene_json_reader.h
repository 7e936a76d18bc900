// Private to the gbr-scene/1 parser: typed, validated reads of JSON values that know where
// they are, so every error comes out as one line "FILE: JSON.PATH: problem" (SPEC 1).
#pragma once

#include "util/error.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace gbr::scene_json {

// ordered_json keeps the file's key order: materials are numbered in file order.
using Json = nlohmann::ordered_json;

// Propagates the error of a Result-returning expression out of the calling function.
#define GBR_TRY(expr)                                                      \
    do {                                                                   \
        if (auto gbr_try_result = (expr); !gbr_try_result)                 \
            return std::unexpected(std::move(gbr_try_result.error()));     \
    } while (false)
#define GBR_TRY_CONCAT_INNER(a, b) a##b
#define GBR_TRY_CONCAT(a, b) GBR_TRY_CONCAT_INNER(a, b)
#define GBR_TRY_ASSIGN_IMPL(result, lhs, expr)                             \
    auto result = (expr);                                                  \
    if (!result) return std::unexpected(std::move(result.error()));        \
    lhs = std::move(*result)
// GBR_TRY_ASSIGN(auto x, readNumber(node)); declares x from the value or returns the error.
#define GBR_TRY_ASSIGN(lhs, expr) \
    GBR_TRY_ASSIGN_IMPL(GBR_TRY_CONCAT(gbr_try_value_, __LINE__), lhs, expr)

// A JSON value plus its path ("lights[3].attenuation") and the file it came from.
class Node {
public:
    Node(const Json& value, std::string path, const std::string& file)
        : value_(&value), path_(std::move(path)), file_(&file) {}

    const Json& json() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return *file_; }

    // The member `key` of this object, if present (null counts as present).
    std::optional<Node> find(std::string_view key) const;
    // The member `key`, or an error "PATH.key: required key is missing".
    Result<Node> require(std::string_view key) const;
    Node element(std::size_t index) const;
    // The path of a member, for messages about a key that is absent.
    std::string childPath(std::string_view key) const;

    // "FILE: PATH: problem" as a BadInput error.
    std::unexpected<Error> error(std::string_view problem) const;

private:
    const Json* value_;
    std::string path_;
    const std::string* file_;
};

// The problems of one scene file, so that one run reports them all: each top-level section and
// each element of materials, lights and objects is validated on its own and its first problem
// recorded (a problem inside one element often hides the next one in it, so finer would
// mislead). Past kMaxReported problems only a count is kept.
class ProblemList {
public:
    static constexpr std::size_t kMaxReported = 20;

    explicit ProblemList(const std::string& file) : file_(&file) {}

    // Records the error of `result`, if any; true when there was none.
    template <class T>
    bool check(const Result<T>& result) {
        if (result) return true;
        add(result.error());
        return false;
    }
    void add(const Error& error);
    bool empty() const { return count_ == 0; }
    // One line per reported problem, then "FILE: and N more problems" when some were left out;
    // the exit code of the first.
    Error error() const;

private:
    const std::string* file_;
    std::vector<Error> reported_;
    std::size_t count_ = 0;
};

// The path of member `key` of the value at `path`: "a.b", or a["odd key"] for keys that are
// not plain identifiers.
std::string memberPath(const std::string& path, std::string_view key);

// "FILE: PATH: problem" where PATH may be empty (then "FILE: problem").
std::unexpected<Error> errorAt(const std::string& file, const std::string& path,
                               std::string_view problem);

// The JSON type name used in messages: "a number", "a string", "null", ...
std::string describeType(const Json& value);
// Shortest round-trip decimal form of a double ("0.1", "1e+20").
std::string formatNumber(double value);
std::string formatVec3(const glm::dvec3& value);

// The candidate a user most likely meant by `given`, or empty: the same name in another case,
// else the closest name that contains `given` or is contained in it (3 letters at least),
// else the closest within an edit distance of a third of `given`'s length (case ignored).
std::string_view nearestName(std::string_view given, std::span<const std::string_view> candidates);
// " (did you mean 'NEAREST'?)", or "" when `nearest` is empty.
std::string didYouMean(std::string_view nearest);

// `node` must be an object whose keys are all in `allowed`; a stray key is reported with
// the nearest allowed spelling when there is one.
Result<void> checkObject(const Node& node, std::span<const std::string_view> allowed);
Result<void> checkObject(const Node& node, std::initializer_list<std::string_view> allowed);
Result<void> checkArray(const Node& node);

// A numeric interval for messages and checks: "in (0, 90]", ">= 0", "> 0".
struct Interval {
    std::optional<double> min, max;
    bool min_open = false, max_open = false;
    bool contains(double value) const;
    std::string describe() const;
};
inline Interval atLeast(double min) { return {min, std::nullopt, false, false}; }
inline Interval above(double min) { return {min, std::nullopt, true, false}; }
inline Interval closed(double min, double max) { return {min, max, false, false}; }

Result<double> readNumber(const Node& node);  // any finite number
Result<double> readNumber(const Node& node, const Interval& interval);
// An integer-valued number in [min, max] (960 and 960.0 both count).
Result<long long> readInteger(const Node& node, long long min, long long max);
Result<bool> readBool(const Node& node);
Result<std::string> readString(const Node& node);
Result<glm::dvec3> readVec3(const Node& node);  // three finite numbers
// Three finite numbers, each inside `interval`.
Result<glm::dvec3> readVec3(const Node& node, const Interval& interval);
// A nonzero direction, returned normalised.
Result<glm::dvec3> readDirection(const Node& node);
// A random seed: an integer in 0..2^64-1 (a decimal-written one only up to 2^53, where doubles
// stop being exact).
Result<std::uint64_t> readSeed(const Node& node);

}  // namespace gbr::scene_json
