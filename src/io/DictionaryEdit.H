#pragma once
/*---------------------------------------------------------------------------*\
Description
    Edit one entry of a dictionary file in place, as OpenFOAM's
    `foamDictionary -entry KEY -set VALUE` does, but keeping the rest of the
    file as it is (comments, layout, #include, $variables, #eval): the entry's
    line is found through the parser (Dictionary::keyPos), its value replaced,
    and the file read again, so a value that does not read is refused and the
    file is left unchanged. Writes are atomic.

Usage
    sgf::setEntryInFile("system/controlDict", "endTime", "0.5");
    sgf::setEntryInFile("constant/cloudProperties", "materials/sand/phi", "30");
    sgfDictionary -dict system/controlDict -entry endTime -set 0.5   (the utility)
\*---------------------------------------------------------------------------*/
#include <filesystem>
#include <string>

namespace sgf {

/// Set the primitive entry `key` ("a/b" for one of a sub-dictionary) of `file` to `value`. The
/// entry must be written in `file` itself, on one line ("key value; // comment"). Throws
/// InputError naming the file, line and key otherwise, or when the new value does not read.
void setEntryInFile(const std::filesystem::path& file, const std::string& key, const std::string& value);

} // namespace sgf
