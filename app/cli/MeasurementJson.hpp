#pragma once
// The `measure --json` object: the keys of DESIGN.md section 4 first, then extras.
#include "Real.hpp"
#include "io/Json.hpp"
#include "observables/Measurement.hpp"

namespace jamscope::cli {

template <class Real>
JsonObject measurementJson(const Measurement<Real>& m) {
    JsonObject o;
    o.number("N", m.N)
        .number("phi", m.phi)
        .number("alpha", m.alpha)
        .number("eta", m.eta)
        .number("gamma", m.gamma)
        .number("Lx", m.Lx)
        .number("Ly", m.Ly)
        .number("energy", m.energy)
        .number("enthalpy", m.enthalpy)
        .number("pressure", m.pressure)
        .number("shear_stress", m.shearStress)
        .number("shear_modulus", m.shearModulus)
        .number("shear_modulus_affine", m.shearModulusAffine)
        .number("bulk_modulus", m.bulkModulus)
        .number("bulk_modulus_affine", m.bulkModulusAffine)
        .number("poly_stress", m.polyStress)
        .number("poly_modulus", m.polyModulus)
        .number("poly_modulus_affine", m.polyModulusAffine)
        .number("contacts", m.contacts)
        .number("contacts_iso", m.contactsIso)
        .number("rattlers", m.rattlers)
        .number("z", m.z)
        .number("force_balance", m.forceBalance)
        .text("precision", toString(precisionOf<Real>()))
        .number("mean_diameter", m.meanDiameter)
        .raw("stress_tensor", "[" + jsonNumber(m.stress(0, 0)) + ", " + jsonNumber(m.stress(0, 1)) +
                                  ", " + jsonNumber(m.stress(1, 1)) + "]")
        .number("poly_stress_fixed_phi", m.polyStressFixedPhi)
        .number("poly_modulus_fixed_phi", m.polyModulusFixedPhi)
        .number("poly_modulus_fixed_phi_affine", m.polyModulusFixedPhiAffine)
        .text("jamming", toString(m.jamming))
        .boolean("stable", m.stable)
        .boolean("shear_modulus_negative", m.shearModulus < 0)
        .text("network", m.network)
        .text("rattler_rule", "fewer than 3 contacts, removed iteratively")
        .text("strain_convention", "x -> x + gamma (Lx/Ly) y; moduli in non-square boxes are "
                                   "(Lx/Ly)^2 times the conventional ones");
    return o;
}

} // namespace jamscope::cli
