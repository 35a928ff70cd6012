#pragma once
/*---------------------------------------------------------------------------*\
Description
    No artificial viscosity: the term is compiled out of the interaction loop.

Usage
    artificialViscosity { type none; }

    | keyword | meaning                          | default |
    | type    | none                             | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/artificialViscosity/ArtificialViscosity.H"

namespace sgf {

class NoViscosity : public ArtificialViscosity {
public:
    explicit NoViscosity(const Dictionary& d) { d.checkKeywords({"type"}); }
    bool active() const override { return false; }
};

} // namespace sgf
