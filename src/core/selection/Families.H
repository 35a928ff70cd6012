#pragma once
/*---------------------------------------------------------------------------*\
Description
    The index of the model families, for `sphGeoFoam -list <family>`. A family
    adds itself with one line next to its base class (in the base's .C file):

        SGF_REGISTER_FAMILY(Kernel, "kernel", "cloudProperties kernel { type ...; }", 10);

    with the keyword that selects its models in the case's dictionaries, where
    that keyword stands, and its rank: the list of the families (the error for
    an unknown one) is in ascending rank (gaps of 10 leave room for a new one).
    The family's models are those of its Registry (Registry.H), each with its
    one-line description.
\*---------------------------------------------------------------------------*/
#include <map>
#include <string>
#include <vector>

namespace sgf {

struct ModelFamily {
    using Models = std::map<std::string, std::string>; ///< model name -> description
    std::string keyword; ///< e.g. "kernel"
    std::string where; ///< where the keyword selects a model, e.g. "cloudProperties kernel { type ...; }"
    int rank = 0; ///< position in the list (ascending)
    Models (*models)() = nullptr; ///< the registered models of the family
};

class Families {
public:
    /// Add a family (at static initialisation); a keyword already there keeps its first entry.
    static bool add(const ModelFamily& f);
    /// The family selected by `keyword`, or nullptr.
    static const ModelFamily* find(const std::string& keyword);
    /// Every family, by rank (then keyword).
    static std::vector<const ModelFamily*> all();
};

} // namespace sgf

/// Add the family of base class `Base` (which has a Base::Registry) to the Families index.
#define SGF_REGISTER_FAMILY(Base, keyword, where, rank)                                                                \
    namespace {                                                                                                        \
    const bool registeredFamily_##Base = ::sgf::Families::add(                                                         \
        {keyword, where, rank, [] { return ::sgf::ModelFamily::Models(Base::Registry::descriptions()); }});            \
    }
