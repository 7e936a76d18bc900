// Expected failures travel as values (GUIDE rule 6): a Result<T> holds either a T or an Error
// whose message is ready for the user and whose code is the process exit status of SPEC 1.
#pragma once

#include <expected>
#include <string>
#include <utility>

namespace gbr {

enum class ExitCode : int {
    Ok = 0,
    Runtime = 1,    // I/O, GL error, out of memory
    BadInput = 2,   // bad usage or invalid input
    NoContext = 3,  // no GL context could be made
};

struct Error {
    ExitCode code = ExitCode::Runtime;
    std::string message;  // "FILE: PLACE: PROBLEM", one line per problem
};

template <class T>
using Result = std::expected<T, Error>;

inline std::unexpected<Error> fail(ExitCode code, std::string message) {
    return std::unexpected(Error{code, std::move(message)});
}
inline std::unexpected<Error> badInput(std::string message) {
    return fail(ExitCode::BadInput, std::move(message));
}
inline std::unexpected<Error> runtimeError(std::string message) {
    return fail(ExitCode::Runtime, std::move(message));
}

}  // namespace gbr
