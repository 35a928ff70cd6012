#pragma once
/*---------------------------------------------------------------------------*\
Description
    The summary setParticles prints: particles per zone and material, per
    material, wall particles per wall, bounding box and total masses.
\*---------------------------------------------------------------------------*/
#include "caseSetup/CaseSetup.H"

#include <ostream>

void printSetupSummary(std::ostream& os, const sgf::ParticleSetup& s);
