#pragma once
// Errors carry context (file, line, keyword) and are thrown, never logged and carried past.
#include <stdexcept>
#include <string>

namespace sgf {

/// Bad user input: a dictionary, a command-line option, a case file. what() is the full message.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
};

/// Something went wrong at run time (I/O failure, numerical breakdown).
class RunError : public std::runtime_error {
public:
    explicit RunError(const std::string& msg) : std::runtime_error(msg) {}
};

} // namespace sgf
