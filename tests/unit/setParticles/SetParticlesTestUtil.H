#pragma once
/*---------------------------------------------------------------------------*\
Description
    Helpers for the setParticles tests: a self-removing temp case folder,
    building a setup from dictionary text (named system/setParticlesDict so
    messages can be checked), the message of the InputError a dictionary
    raises; mentions() checks that a message names what it should.
\*---------------------------------------------------------------------------*/
#include "caseSetup/CaseSetup.H"
#include "core/dictionary/Dictionary.H"
#include "Mentions.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace sgf::test::setParticles {

namespace fs = std::filesystem;

class TempCase {
public:
    explicit TempCase(const std::string& tag) {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
            ("sgf-setParticles-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_ / "system");
    }
    ~TempCase() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;
    const fs::path& path() const { return path_; }
    void write(const std::string& rel, const std::string& text) const {
        fs::create_directories((path_ / rel).parent_path());
        std::ofstream(path_ / rel) << text;
    }

private:
    fs::path path_;
};

inline const char* kDictName = "system/setParticlesDict";

inline ParticleSetup build(const std::string& text,
                           const fs::path& caseDir = fs::temp_directory_path() / "sgf-no-such-case",
                           bool fromMesh = false) {
    const Dictionary d = Dictionary::fromString(text, kDictName);
    return buildParticleSetup(d, SetupOptions{caseDir, fromMesh});
}

/// The message of the InputError that building from `text` throws ("" if none).
inline std::string errorOf(const std::string& text,
                           const fs::path& caseDir = fs::temp_directory_path() / "sgf-no-such-case",
                           bool fromMesh = false) {
    try {
        build(text, caseDir, fromMesh);
    } catch (const InputError& e) { return e.what(); }
    return "";
}

using sgf::test::mentions; // an error message holds every part (Mentions.H)

/// The 2-D column of the setParticles documentation: 0.2 m x 0.1 m, dx 2 mm.
inline std::string column2D(const std::string& extra = "", const std::string& blocks = "") {
    return "convertToMeters 0.001;\n"
           "dimension 2;\n"
           "particleSpacing 2;\n"
           "vertices ( (0 0 0) (200 0 0) (200 100 0) (0 100 0) (0 0 1) (200 0 1) (200 100 1) (0 100 1) );\n" +
        (blocks.empty() ? std::string("blocks ( hex (0 1 2 3 4 5 6 7) column (100 50 1) );\n") : blocks) +
        "materials { column sand; }\n"
        "density { sand 2650; clay 1800; }\n" +
        extra;
}

} // namespace sgf::test::setParticles
