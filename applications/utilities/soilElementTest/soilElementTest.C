/*---------------------------------------------------------------------------*\
Application
    soilElementTest

Description
    Material-point driver: one particle of any registered constitutive model
    (the solver's own code) through monotonic or cyclic simple shear, strain
    controlled at a given rate. Writes the stress-strain curves and, for cyclic
    tests, the secant modulus G/Gmax and the damping per amplitude:
        postProcessing/soilElementTest/0/stressStrain.dat
        postProcessing/soilElementTest/0/modulusDamping.dat
    Settings in system/soilElementTestDict (src/materialPoint/SoilElementTest.H).

Usage
    soilElementTest [-case DIR] [-dict FILE]
\*---------------------------------------------------------------------------*/
#include "core/args/ArgList.H"
#include "core/error/Error.H"
#include "materialPoint/SoilElementTest.H"

#include <filesystem>
#include <iostream>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

int run(int argc, char** argv) {
    ArgList args("soilElementTest",
                 "Drive one material point of a constitutive model through monotonic or cyclic simple\n"
                 "shear (system/soilElementTestDict); writes postProcessing/soilElementTest/0/.",
                 {{"dict", "file", "read this dictionary instead of system/soilElementTestDict"}});
    if (!args.parse(argc, argv)) return 0;
    args.printBanner();
    const fs::path caseDir = args.caseDir();
    fs::path dictFile = args.found("dict") ? fs::path(args.get("dict")) : caseDir / "system" / "soilElementTestDict";
    if (args.found("dict") && dictFile.is_relative() && !fs::exists(dictFile)) dictFile = caseDir / dictFile;
    if (!fs::exists(dictFile))
        throw InputError("soilElementTest: cannot find " + dictFile.string() +
                         "\n  e.g. material { type druckerPrager; rho 1800; K 5e6; nu 0.45; phi 0; c 10e3; }\n"
                         "       test { type cyclicSimpleShear; amplitudes (1e-4 1e-3 1e-2); rate 0.01; }");
    std::cout << "Reading " << dictFile.string() << "\n";
    const ElementTestResult r = runSoilElementTest(Dictionary::fromFile(dictFile), &std::cout);
    writeSoilElementTest(caseDir, r);
    std::cout << "Wrote " << (caseDir / "postProcessing" / "soilElementTest" / "0").string() << "\n\nEnd\n"
              << std::endl;
    return 0;
}

} // namespace

int main(int argc, char** argv) { return sgf::guardedMain(run, argc, argv); }
