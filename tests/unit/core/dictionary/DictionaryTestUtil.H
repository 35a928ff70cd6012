#pragma once
// Helpers for the Dictionary* unit tests.
#include "core/dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <string>

namespace sgfTest {

/// what() of the sgf::InputError that f throws, or "<no error>".
template <class F> std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const sgf::InputError& e) { return e.what(); }
    return "<no error>";
}

/// Message of parsing `text` as "<name>".
inline std::string parseError(const std::string& text, const std::string& name = "t") {
    return inputErrorOf([&] { sgf::Dictionary::fromString(text, name); });
}

inline std::string dictData(const std::string& rel) { return std::string(SGF_TEST_DATA) + "/dictionary/" + rel; }

} // namespace sgfTest

/// The message contains `part`.
#define EXPECT_HAS(msg, part) EXPECT_NE(std::string(msg).find(part), std::string::npos) << "message: " << (msg)
