#pragma once
/*---------------------------------------------------------------------------*\
Description
    Run-time selection: a model family keeps a name -> constructor table; a
    model adds itself with one line in its own .C file:

        SGF_REGISTER(Kernel, CubicSpline, "cubicSpline", "cubic B-spline, support 2h (Monaghan & Lattanzio 1985)");

    The description is what `sphGeoFoam -list <family>` prints beside the name.

    Family::New(dict, ...) reads `type` and builds the model; an unknown name
    is an error naming the file, line and every valid name (sorted).

    The family itself is listed in the Families index (Families.H) with one
    SGF_REGISTER_FAMILY line next to its base class.
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Families.H"

#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sgf {

template <class Base, class... Args> class Registry {
public:
    using Constructor = std::function<std::unique_ptr<Base>(Args...)>;

    static std::map<std::string, Constructor>& table() {
        static std::map<std::string, Constructor> t;
        return t;
    }
    static bool add(const std::string& name, Constructor c, const std::string& description) {
        table()[name] = std::move(c);
        descriptions()[name] = description;
        return true;
    }
    /// One line per model: what it is (from its registration).
    static std::map<std::string, std::string>& descriptions() {
        static std::map<std::string, std::string> d;
        return d;
    }
    static std::vector<std::string> names() {
        std::vector<std::string> n;
        for (const auto& kv : table()) n.push_back(kv.first);
        return n;
    }
    /// Look up `type` in d (or `typeKey`), throwing a located error listing valid names.
    static const Constructor& lookup(const Dictionary& d, const std::string& family,
                                     const std::string& typeKey = "type") {
        const std::string name = d.get<std::string>(typeKey);
        auto it = table().find(name);
        if (it == table().end()) {
            std::ostringstream msg;
            msg << "unknown " << family << " type '" << name << "'";
            const std::string close = closestMatch(name, names());
            if (!close.empty()) msg << " (did you mean '" << close << "'?)";
            msg << ". Valid " << family << " types:";
            for (const auto& n : names()) msg << ' ' << n;
            d.error(typeKey, msg.str());
        }
        return it->second;
    }
};

} // namespace sgf

#define SGF_REGISTER_CONCAT2(a, b) a##b
#define SGF_REGISTER_CONCAT(a, b) SGF_REGISTER_CONCAT2(a, b)
/// Register `Model` (derived from Family) under `name` in Family::Registry, with a one-line
/// description for -list.
#define SGF_REGISTER(Family, Model, name, description)                                                                 \
    namespace {                                                                                                        \
    const bool SGF_REGISTER_CONCAT(registered_, Model) = Family::Registry::add(                                        \
        name,                                                                                                          \
        [](auto&&... a) -> std::unique_ptr<Family> {                                                                   \
            return std::make_unique<Model>(std::forward<decltype(a)>(a)...);                                           \
        },                                                                                                             \
        description);                                                                                                  \
    }
