// setEntryInFile: one entry's value replaced on its own line; see DictionaryEdit.H.
#include "io/DictionaryEdit.H"

#include "core/dictionary/Dictionary.H"
#include "io/AtomicFiles.H"

#include <fstream>
#include <sstream>
#include <vector>

namespace sgf {

namespace fs = std::filesystem;

void setEntryInFile(const fs::path& file, const std::string& key, const std::string& value) {
    const Dictionary d = Dictionary::fromFile(file);
    const std::string where = file.string() + ": entry '" + key + "'";
    if (!d.found(key)) throw InputError(where + " is not in the file (nothing to set; keys: a, or a/b inside a)");
    if (d.isDict(key)) throw InputError(where + " is a dictionary: set one of its entries (" + key + "/...)");
    const SourcePos pos = d.keyPos(key);
    if (!pos.file || fs::path(*pos.file).lexically_normal() != file.lexically_normal())
        throw InputError(where + " is written in " + (pos.file ? *pos.file : std::string("another file")) +
                         ": set it there");
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::vector<std::string> lines;
    for (std::string l; std::getline(ss, l);) lines.push_back(l);
    const std::string last = key.substr(key.rfind('/') + 1);
    std::string& line = lines.at(static_cast<std::size_t>(pos.line - 1));
    const std::size_t k = line.find(last);
    const std::size_t semi = k == std::string::npos ? k : line.find(';', k + last.size());
    const std::string before = k == std::string::npos ? "" : line.substr(0, k);
    if (k == std::string::npos || before.find_first_not_of(" \t{") != std::string::npos || semi == std::string::npos)
        throw InputError(pos.str() + ": entry '" + key +
                         "' is not written as 'key value;' on one line: edit it by hand");
    const std::size_t valueAt = line.find_first_not_of(" \t", k + last.size());
    const std::string gap = line.substr(k + last.size(), valueAt - k - last.size());
    line = line.substr(0, k + last.size()) + (gap.empty() ? " " : gap) + value + line.substr(semi);
    std::string text;
    for (const auto& l : lines) text += l + '\n';
    try { // the new value must read (and the file with it)
        Dictionary::fromString(text, file.string());
    } catch (const InputError& e) {
        throw InputError(where + ": the value '" + value + "' does not read: " + e.what());
    }
    writeFileAtomic(file, text);
}

} // namespace sgf
