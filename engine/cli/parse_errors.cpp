#include "cli/parse_errors.h"

#include <regex>
#include <sstream>

namespace gbr::cli {
namespace {

// The subcommand that was being parsed (the first one given), or null.
const CLI::App* activeCommand(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands({}))
        if (sub->parsed()) return sub;
    return nullptr;
}

// What a value of the option should look like: "a number", "an integer", "a value".
std::string expectedValue(const CLI::App* command, const std::string& name) {
    const CLI::Option* option = command ? command->get_option_no_throw(name) : nullptr;
    if (option && option->get_expected_max() == 0) return "nothing (it is a switch) or true/false";
    const std::string type = option ? option->get_type_name() : "";
    if (type.starts_with("FLOAT")) return "a number";
    if (type.starts_with("INT") || type.starts_with("UINT")) return "an integer";
    return "a value";
}

// "{auto,forward,deferred-naive}" -> "auto, forward, deferred-naive"
std::string listOf(const std::string& braced) {
    std::string items = braced.size() >= 2 ? braced.substr(1, braced.size() - 2) : braced;
    std::string out;
    for (char c : items) out += c == ',' ? std::string(", ") : std::string(1, c);
    return out;
}

std::string rewordExtras(const std::string& list) {
    std::istringstream words(list);
    std::string word, options, arguments;
    while (words >> word) {
        std::string& into = word.starts_with("-") ? options : arguments;
        into += (into.empty() ? "'" : ", '") + word + "'";
    }
    std::string out;
    if (!options.empty()) out = "unknown option " + options;
    if (!arguments.empty())
        out += (out.empty() ? "" : "; ") + std::string("unexpected argument ") + arguments;
    return out;
}

std::string reword(const CLI::App* command, const std::string& what) {
    static const std::regex at_most(R"(^(\S+): At Most (\d+) required but received (\d+)$)");
    static const std::regex at_least(R"(^(\S+): At least (\d+) required but received (\d+)$)");
    static const std::regex missing_value(R"(^(\S+): \d+ required \S+ missing$)");
    static const std::regex exactly(R"(^Expected exactly (\d+) arguments to (\S+), got (\d+)$)");
    static const std::regex not_converted(R"(^Could not convert: (\S+) = (.*)$)");
    static const std::regex not_member(R"(^(\S+): (.*) not in (\{.*\})$)");
    static const std::regex flag_value(R"(^(\S+): (Should be true/false or a number|too many inputs for a flag)$)");
    static const std::regex extras(R"(^The following arguments? (?:was|were) not expected: (.*)$)");
    static const std::regex required(R"(^(\S+) is required$)");
    static const std::regex excludes(R"(^(\S+) excludes (\S+)$)");
    std::smatch m;
    if (std::regex_match(what, m, at_most))
        return m[1].str() + ": given " + m[3].str() + " times; give it once";
    if (std::regex_match(what, m, at_least))
        return m[1].str() + ": needs " + m[2].str() + " values, got " + m[3].str();
    if (std::regex_match(what, m, missing_value))
        return m[1].str() + ": needs " + expectedValue(command, m[1]) + " after it";
    if (std::regex_match(what, m, exactly))
        return m[2].str() + ": needs " + m[1].str() + " values, got " + m[3].str();
    if (std::regex_match(what, m, not_converted))
        return m[1].str() + ": expected " + expectedValue(command, m[1]) + ", got '" + m[2].str() + "'";
    if (std::regex_match(what, m, not_member)) {
        return m[1].str() + ": '" + m[2].str() + "' is not one of " + listOf(m[3]);
    }
    if (std::regex_match(what, m, flag_value)) return m[1].str() + ": is a switch and takes no value";
    if (std::regex_match(what, m, extras)) return rewordExtras(m[1]);
    if (what == "A subcommand is required") return "no command given";
    if (std::regex_match(what, m, required))
        return (m[1].str().starts_with("-") ? "missing option " : "missing argument ") + m[1].str();
    if (std::regex_match(what, m, excludes))
        return m[1].str() + " and " + m[2].str() + " cannot be used together";
    // Anything else: CLI11's words, starting lower case like the rest of gbr's messages.
    std::string out = what;
    if (!out.empty() && out[0] >= 'A' && out[0] <= 'Z') out[0] = char(out[0] - 'A' + 'a');
    return out;
}

}  // namespace

std::string plainParseError(const CLI::App& app, const CLI::ParseError& error) {
    const CLI::App* command = activeCommand(app);
    const std::string help = command ? "gbr " + command->get_name() + " --help" : "gbr --help";
    return reword(command, error.what()) + " (see " + help + ")";
}

}  // namespace gbr::cli
