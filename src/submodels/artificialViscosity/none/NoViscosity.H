#pragma once
/*---------------------------------------------------------------------------*\
Description
    No artificial viscosity: the term is compiled out of the momentum sums.

Usage
    artificialViscosity { type none; }

    | keyword | meaning                          | default |
    | type    | none                             | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/artificialViscosity/ViscosityModel.H"

namespace sgf {

class NoViscosity : public ViscosityModel<NoViscosityFormula> {
public:
    explicit NoViscosity(const Dictionary& d) { d.checkKeywords({"type"}); }
    bool active() const override { return false; }
    NoViscosityFormula formula() const override { return {}; }
};

} // namespace sgf
