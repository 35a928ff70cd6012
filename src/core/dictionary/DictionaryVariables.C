// Dictionary::checkKeywordsAllowingVariables: an unknown primitive entry is a user variable
// when a $name of the reading used it or an #include'd file defined it; see Dictionary.H.
#include "core/dictionary/DictionaryDetail.H"

#include <algorithm>

namespace sgf {

using namespace dictionaryDetail;

void Dictionary::checkKeywordsAllowingVariables(const std::vector<std::string>& allowed) const {
    std::vector<std::string> accepted = allowed;
    for (const auto& e : entries()) {
        if (e.dict || std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
        const bool included = e.pos.file && pos().file && *e.pos.file != *pos().file;
        if (e.referenced || included) {
            accepted.push_back(e.key);
            continue;
        }
        if (!closestMatch(e.key, allowed).empty()) continue; // a near-miss: checkKeywords says "did you mean"
        throw InputError(e.pos.str() + ": unknown keyword '" + e.key + "'" + where(*this) +
                         ": it is no keyword here, and no $" + e.key +
                         " uses it as a variable. Valid keywords: " + listNames(allowed, 100));
    }
    checkKeywords(accepted);
}

} // namespace sgf
