#pragma once
// For the unit tests of error messages: success when a message holds every part (the file:line,
// the keyword, the values it should name), else a failure that shows the message.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace sgf::test {

inline ::testing::AssertionResult mentions(const std::string& msg, std::initializer_list<const char*> parts) {
    if (msg.empty()) return ::testing::AssertionFailure() << "no error was raised";
    for (const char* p : parts)
        if (msg.find(p) == std::string::npos)
            return ::testing::AssertionFailure() << "message lacks '" << p << "':\n" << msg;
    return ::testing::AssertionSuccess();
}

} // namespace sgf::test
