#pragma once
/*---------------------------------------------------------------------------*\
Description
    No tensile-instability remedy: nothing is added to the pair loop or the
    step (the default when cloudProperties has no tensileInstability).

Usage
    tensileInstability { type none; }

    | keyword | meaning                          | default |
    | type    | none                             | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/tensileInstability/TensileInstability.H"

namespace sgf {

class NoTensileCorrection : public TensileInstability {
public:
    explicit NoTensileCorrection(const Dictionary& d) { d.checkKeywords({"type"}); }
    std::string describe() const override { return "none"; }
};

} // namespace sgf
