// Dictionary::checkKeywordsAllowingVariables: unknown primitive entries that are no near-miss
// of a keyword are user variables (used through $name); see Dictionary.H.
#include "core/dictionary/Dictionary.H"

#include <algorithm>

namespace sgf {

void Dictionary::checkKeywordsAllowingVariables(const std::vector<std::string>& allowed) const {
    std::vector<std::string> accepted = allowed;
    for (const auto& e : entries()) {
        if (e.dict || std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
        if (closestMatch(e.key, allowed).empty()) accepted.push_back(e.key);
    }
    checkKeywords(accepted);
}

} // namespace sgf
