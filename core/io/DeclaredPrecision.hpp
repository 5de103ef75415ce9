#pragma once
// Internal to the text readers: a file that says which precision it was written in is parsed in
// that precision and then rounded or widened to the caller's, exactly like H5MD, and checked
// again (rounding can move a marginal state out of validity); a file that does not say is parsed
// straight into the caller's precision, so that no decimal digit it has is lost.
#include "Error.hpp"
#include "packing/Packing.hpp"
#include <optional>
#include <string>

namespace jamscope {

/// parse(zero) parses the file in the type of zero (double or long double); name names the file.
template <class Real, class Parse>
Packing<Real> inDeclaredPrecision(const std::optional<Precision>& declared, const std::string& name,
                                  Parse&& parse) {
    if (!declared || *declared == precisionOf<Real>())
        return parse(Real(0));
    Packing<Real> p = *declared == Precision::Double
                          ? convertPacking<Real>(parse(0.0))
                          : convertPacking<Real>(parse(static_cast<long double>(0)));
    try {
        p.validate();
    } catch (const BadInput& e) {
        throw BadInput("'" + name + "': after conversion to " + toString(precisionOf<Real>()) +
                       ": " + e.what());
    }
    return p;
}

} // namespace jamscope
