#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "InputOptions.hpp"
#include "OutputFiles.hpp"
#include "io/Json.hpp"
#include "io/PackingFile.hpp"
#include "minimization/Minimizer.hpp"
#include <iostream>

namespace jamscope::cli {

namespace {

const char* help = R"(Usage: jamscope-cli minimize IN -o OUT [--tol T] [--precision double|long]
                             [--max-steps K] [--no-newton] [--fire2] [--newton-switch S]
                             [--json] [--frame K] [--type-diameter T:D,...]

Minimizes the energy of the configuration in IN at fixed box (FIRE, then a Newton polish with the
exact sparse Hessian) until sum_i |f_i| < T (default 1e-14), and writes OUT. Reports the FIRE and
Newton iterations, the time and the force balance reached. Exit code 3 if T was not reached (OUT
is still written, with the best state; the status says why).
--fire2: FIRE 2.0 (Guenole et al. 2020) instead of the FIRE of Bitzek et al. 2006.
--newton-switch S: FIRE hands over to the Newton polish below sum_i |f_i| < S N (default 1e-7).
)";

template <class Real>
int minimizeFile(Arguments& a, const std::string& in, const PackingReadOptions& input,
                 const std::string& out, bool json) {
    MinimizerSettings s;
    s.tolerance = a.real("tol", Range::openBelow(0, 1)).value_or(1e-14);
    s.maxFireSteps = a.integer("max-steps", 1, 1L << 40).value_or(s.maxFireSteps);
    s.useNewton = !a.flag("no-newton");
    if (a.flag("fire2"))
        s.fire = FireParameters::fire2();
    s.newtonSwitch = a.real("newton-switch", Range::openBelow(0, 1e3)).value_or(s.newtonSwitch);
    s.cancel = Interrupt::flag();
    a.finish();
    OutputFiles outputs("minimize");
    outputs.input("the input IN", in);
    outputs.add("-o", out, OutputFiles::Kind::Packing);
    Packing<Real> p = readPacking<Real>(in, input);
    const MinimizationReport r = minimize(p, s);
    if (r.status == MinimizationStatus::Cancelled)
        throw jamscope::Cancelled("minimize: interrupted");
    outputs.write(out, [&](const std::string& file) { writePacking(file, p); });
    outputs.commit();
    JsonObject o;
    o.text("file", out)
        .text("precision", toString(precisionOf<Real>()))
        .text("status", toString(r.status))
        .number("force_balance", r.forceBalance)
        .number("tolerance", s.tolerance)
        .number("floor_estimate", r.floorEstimate)
        .number("energy", r.energy)
        .number("fire_steps", r.fireSteps)
        .number("newton_steps", r.newtonSteps)
        .number("seconds", r.seconds);
    if (json)
        std::cout << o.str() << '\n';
    else
        std::cout << "minimize: " << toString(r.status) << ", sum|f| = " << r.forceBalance
                  << " (tolerance " << s.tolerance << "), " << r.fireSteps << " FIRE + "
                  << r.newtonSteps << " Newton steps, " << r.seconds << " s, wrote " << out << '\n';
    if (!r.converged()) {
        std::cerr << "minimize: warning: stopped with status '" << toString(r.status)
                  << "' above the tolerance (rounding floor about " << r.floorEstimate << ")\n";
        return NotConverged;
    }
    return Ok;
}

} // namespace

int minimizeCommand(const std::vector<std::string>& args) {
    Arguments a("minimize", args, {"json", "no-newton", "fire2", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << '\n' << inputOptionsHelp;
        return Ok;
    }
    const auto out = a.text("o");
    const bool json = a.flag("json");
    const auto precisionName = a.text("precision");
    if (a.positional().size() != 1 || !out)
        throw UsageError("minimize: give one input file and -o OUT (see --help)");
    const std::string in = a.positional()[0];
    const PackingReadOptions input = inputOptions(a, in);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(in);
    Interrupt::install();
    return withPrecision(precision, [&](auto zero) {
        return minimizeFile<decltype(zero)>(a, in, input, *out, json);
    });
}

} // namespace jamscope::cli
