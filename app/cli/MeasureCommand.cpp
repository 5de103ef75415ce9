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
FILE: .h5 (an H5MD packing or trajectory), .xyz, .data/.lmp (LAMMPS data), .dump/.lammpstrj
(LAMMPS dump).
)";

template <class Real>
int measureFile(const std::string& path, const PackingReadOptions& input, bool json) {
    const Packing<Real> p = readPacking<Real>(path, input);
    const JsonObject o = measurementJson(measure(p));
    if (json) {
        std::cout << o.str() << '\n';
        return Ok;
    }
    for (const auto& [key, value] : o.fields())
        std::cout << key << std::string(key.size() < 30 ? 30 - key.size() : 1, ' ') << value
                  << '\n';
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
