#pragma once
// A small landscape shared by the landscape tests: the shear preset's N = 8 packing (eta = 0.2,
// seed 8, p = 1e-4, double precision) on a 13 x 33 grid around gamma = 0.01, phi = 0.82, where it
// has isostatic and hyperstatic families, unjammed cells, and point and jump boundaries in both
// directions (about a second to compute). Computed once per test executable.
#include "generation/JammingGenerator.hpp"
#include "io/LandscapeFile.hpp"
#include <QTemporaryDir>
#include <fstream>
#include <iterator>

namespace landscapeFixtures {

using Real = double;

inline const jamscope::Packing<Real>& source() {
    static const jamscope::Packing<Real> p = [] {
        jamscope::JammingSpec s;
        s.n = 8;
        s.eta = 0.2;
        s.seed = 8;
        s.pressure = 1e-4;
        return jamscope::generateJammed<Real>(s).packing;
    }();
    return p;
}

inline jamscope::LandscapeSpec spec() {
    jamscope::LandscapeSpec s;
    s.strain = jamscope::Protocol::Shear;
    s.strainAxis = jamscope::parseAxis("0.004:0.016:1e-3", "strain");
    s.phiAxis = jamscope::parseAxis("0.812:0.828:5e-4", "phi");
    s.below = 0.79;
    return s;
}

inline jamscope::Landscape<Real> compute(const jamscope::LandscapeSpec& s, int threads,
                                         const jamscope::Packing<Real>& p = source()) {
    jamscope::Landscape<Real> ls = jamscope::prepareLandscape(s, p);
    jamscope::ComputeSettings<Real> settings;
    settings.threads = threads;
    jamscope::computeLandscape(ls, settings);
    return ls;
}

/// The shared landscape and its analysis.
inline const jamscope::Landscape<Real>& landscape() {
    static const jamscope::Landscape<Real> ls = compute(spec(), 2);
    return ls;
}

inline const jamscope::LandscapeAnalysis& analysis() {
    static const jamscope::LandscapeAnalysis a = jamscope::analyzeLandscape(landscape());
    return a;
}

/// The short names the landscape tests use for the shared landscape and its analysis.
inline const jamscope::Landscape<Real>& ls() {
    return landscape();
}
inline const jamscope::LandscapeAnalysis& an() {
    return analysis();
}

/// Equal values, bit for bit (two NaNs are equal: an unstable state has no modulus).
inline bool sameChange(const jamscope::ContactChange& a, const jamscope::ContactChange& b) {
    return a.strain == b.strain && a.bracketLow == b.bracketLow && a.bracketHigh == b.bracketHigh &&
           a.type == b.type && a.added == b.added && a.removed == b.removed &&
           a.dEnergy == b.dEnergy && a.dModulus == b.dModulus &&
           a.displacementExcess == b.displacementExcess;
}

inline bool sameReal(Real a, Real b) {
    return a == b || (std::isnan(a) && std::isnan(b));
}

inline bool sameCell(const jamscope::LandscapeCell<Real>& a,
                     const jamscope::LandscapeCell<Real>& b) {
    if (a.computed != b.computed)
        return false;
    if (!a.computed)
        return true;
    return *a.network == *b.network && a.jammed == b.jammed && a.contacts == b.contacts &&
           a.contactsIso == b.contactsIso && a.rattlers == b.rattlers && a.z == b.z &&
           a.energy == b.energy && a.pressure == b.pressure && a.stress == b.stress &&
           sameReal(a.modulus, b.modulus) && sameReal(a.stressRate, b.stressRate) &&
           sameReal(a.pressureRate, b.pressureRate) && a.phi == b.phi &&
           a.forceBalance == b.forceBalance && a.status == b.status && a.box == b.box &&
           a.eta == b.eta && a.positions == b.positions;
}

inline std::string bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace landscapeFixtures
