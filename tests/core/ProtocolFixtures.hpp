#pragma once
// Small jammed packings shared by the protocol and event tests (fixed seeds; each is generated once
// per test executable). Their events were inspected by hand: shearAtPhi (N = 16, p = 1e-3) has a
// jump near gamma = 0.0046 and point changes at 0.0120 (added) and 0.0149 (removed);
// shearAtPressure (N = 16, p = 1e-4) has a jump near 0.0039 and a point-change pair at
// 0.0120/0.0123.
#include "Error.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "protocols/StrainRun.hpp"
#include <map>

namespace fixtures {

using Real = long double;

inline const jamscope::Packing<Real>& jammed(double pressure, double alpha = 2) {
    static std::map<std::pair<double, double>, jamscope::Packing<Real>> cache;
    auto it = cache.find({pressure, alpha});
    if (it == cache.end()) {
        jamscope::JammingSpec s;
        s.n = 16;
        s.pressure = pressure;
        s.seed = 5;
        s.alpha = alpha;
        it =
            cache
                .emplace(std::make_pair(pressure, alpha), jamscope::generateJammed<Real>(s).packing)
                .first;
    }
    return it->second;
}

inline jamscope::ProtocolSpec spec(jamscope::Protocol protocol, jamscope::Ensemble ensemble,
                                   double pressure = 0) {
    jamscope::ProtocolSpec s;
    s.protocol = protocol;
    s.ensemble = ensemble;
    s.targetPressure = pressure;
    s.minimizer.tolerance = jamscope::paperTolerance(ensemble);
    return s;
}

inline jamscope::RunSettings run(double target, double step, bool adaptive = false) {
    jamscope::RunSettings r;
    r.target = target;
    r.step = step;
    r.adaptive = adaptive;
    return r;
}

} // namespace fixtures
