#include "core/selection/Families.H"

#include <algorithm>

namespace sgf {

namespace {
std::map<std::string, ModelFamily>& index() {
    static std::map<std::string, ModelFamily> i; // built on first use: the families register at static init
    return i;
}
} // namespace

bool Families::add(const ModelFamily& f) { return index().emplace(f.keyword, f).second; }

const ModelFamily* Families::find(const std::string& keyword) {
    const auto it = index().find(keyword);
    return it == index().end() ? nullptr : &it->second;
}

std::vector<const ModelFamily*> Families::all() {
    std::vector<const ModelFamily*> v;
    for (const auto& kv : index()) v.push_back(&kv.second);
    std::stable_sort(v.begin(), v.end(), [](const ModelFamily* a, const ModelFamily* b) { return a->rank < b->rank; });
    return v;
}

} // namespace sgf
