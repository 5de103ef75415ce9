#include "Arguments.hpp"
#include "Commands.hpp"
#include "InputOptions.hpp"
#include "MeasurementJson.hpp"
#include "io/PackingFile.hpp"
#include <iostream>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli measure FILE [--json] [--precision double|long] [--frame K]
                            [--type-diameter T:D,...]

Prints every observable of the packing in FILE as it is (no minimization): energy, pressure,
stresses, the shear, bulk and polydispersity moduli (affine part and total along the quasistatic
path, by linear response), contacts, rattlers and force balance. Units: eps = 1, lengths of the
file (<sigma> = 1 for generated packings). The file's own precision is used unless --precision is
given. Poly quantities are at fixed box (the paper's Eqs.); *_fixed_phi along the fixed-phi path.

Rattlers are disks with fewer than 3 contacts, removed iteratively. Energy, pressure and stresses
use every contact. The moduli, affine parts included, use only the backbone: contacts that involve
a rattler are left out. A rattler sits anywhere in its cage, and a contact's stiffness does not
vanish with its overlap (alpha = 2), so a rattler touching with an overlap of 1e-16 would change
the affine G by a finite amount (1.2 % in the case of issue 11).
stable: the backbone Hessian at fixed box (rattlers and the two translations removed) is positive
definite: the state is a minimum and the relaxed moduli are defined (null otherwise).
A stable state can have G < 0 (shear_modulus_negative: true, and a note in the text output): it is
a minimum at fixed strain, but U is concave along the quasistatic shear path, so it would not stay
put if a shear stress were imposed instead of the strain. More in docs/observables.md.
FILE: .h5 (an H5MD packing or trajectory), .xyz, .data/.lmp (LAMMPS data), .dump/.lammpstrj
(LAMMPS dump).
)";

template <class Real>
int measureFile(const std::string& path, const PackingReadOptions& input, bool json) {
    const Packing<Real> p = readPacking<Real>(path, input);
    const Measurement<Real> m = measure(p);
    const JsonObject o = measurementJson(m);
    if (json) {
        std::cout << o.str() << '\n';
        return Ok;
    }
    for (const auto& [key, value] : o.fields())
        std::cout << key << std::string(key.size() < 30 ? 30 - key.size() : 1, ' ') << value
                  << '\n';
    if (m.stable && m.shearModulus < 0)
        std::cout << "note: G < 0 in a stable state: a minimum at fixed strain, unstable if the "
                     "shear stress were imposed\n";
    return Ok;
}

} // namespace

int measureCommand(const std::vector<std::string>& args) {
    Arguments a("measure", args, {"json", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << '\n' << inputOptionsHelp;
        return Ok;
    }
    const bool json = a.flag("json");
    const auto precisionName = a.text("precision");
    if (a.positional().size() != 1)
        throw UsageError("measure: give exactly one FILE (see --help)");
    const std::string path = a.positional()[0];
    const PackingReadOptions input = inputOptions(a, path);
    a.finish();
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(path);
    return withPrecision(precision,
                         [&](auto zero) { return measureFile<decltype(zero)>(path, input, json); });
}

} // namespace jamscope::cli
