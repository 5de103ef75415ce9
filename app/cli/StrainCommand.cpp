#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "StrainRun.hpp"
#include "io/EventsFile.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include <cmath>
#include <iostream>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli strain IN --protocol shear|poly|compress --ensemble phi|pressure
                           [--pressure P] --to Q [--step D | --adaptive] [--refine TOL]
                           -o TRAJ.h5 [--events EVENTS.json] [--tol T] [--precision double|long]

Applies a quasistatic deformation to the packing in IN (the paper's Sec. II): each step is the
affine map followed by minimization of U (fixed phi) or H = U + p_t A (fixed pressure, p_t from
--pressure, or the packing's own pressure if omitted). The strain is gamma (shear), eta
(polydispersity) or phi (compression, fixed phi only); --to is the final strain, which may be
below the start (strain reversal). --step D takes uniform steps (default 1e-4); --adaptive grows
the step while the contact network is unchanged and the linear-response prediction holds, and cuts
it at events. Every contact change is located by bisection to a bracket of TOL (default 1e-9, at
most 1e-7; down to 1e-12 or the precision floor) and classified as a point or jump change (see
docs/events.md). Writes the trajectory (H5MD: positions and observables per step) and the events
(JSON list). Ctrl-C stops the run and writes everything computed so far.
Default tolerance: 1e-14 at fixed phi, 1e-13 at fixed pressure (the paper's).
)";

template <class Real>
int strain(Arguments& a, const std::string& in, const std::string& out) {
    ProtocolSpec spec;
    spec.protocol = parseProtocol(a.text("protocol").value_or("shear"));
    spec.ensemble = parseEnsemble(a.text("ensemble").value_or("phi"));
    const auto pressure = a.real("pressure", 0, 1);
    RunSettings run;
    const auto to = a.real("to", -1e6, 1e6);
    if (!to)
        throw UsageError("strain: --to Q (the final strain) is required");
    run.target = *to;
    run.adaptive = a.flag("adaptive");
    const auto step = a.real("step", 1e-15, 1);
    if (step && run.adaptive)
        throw UsageError("strain: give --step or --adaptive, not both");
    run.step = step.value_or(1e-4);
    run.refine = a.real("refine", 1e-15, 1e-7).value_or(1e-9);
    const double defaultTol = spec.ensemble == Ensemble::FixedPressure ? 1e-13 : 1e-14;
    spec.minimizer.tolerance = a.real("tol", 0, 1).value_or(defaultTol);
    const auto eventsPath = a.text("events");
    a.finish();
    spec.minimizer.cancel = Interrupt::flag();
    run.cancel = Interrupt::flag();

    Packing<Real> initial = readPacking<Real>(in);
    if (spec.ensemble == Ensemble::FixedPressure) {
        if (pressure) {
            spec.targetPressure = *pressure;
        } else {
            Interaction<Real> interaction;
            spec.targetPressure = static_cast<double>(
                virialPressure(interaction.contacts(initial), initial.alpha, initial.box.area()));
            if (!(spec.targetPressure > 0))
                throw BadInput("strain: the packing has no pressure; give --pressure P");
        }
    } else if (pressure) {
        throw UsageError("strain: --pressure needs --ensemble pressure");
    }

    QuasistaticProtocol<Real> protocol(initial, spec);
    const double start = protocol.strain();
    const std::string name = strainName(spec.protocol);
    RunCallbacks<Real> callbacks;
    callbacks.onStep = [&](const StateRecord<Real>& r, const Packing<Real>&) {
        const double done = run.target == start ? 1 : (r.strain - start) / (run.target - start);
        std::cerr << "\rstrain: " << name << " = " << r.strain << " (" << int(100 * done)
                  << "%), contacts " << r.contacts << "/" << r.contactsIso << "   " << std::flush;
    };
    const RunResult<Real> result = runStrain(protocol, run, callbacks);
    std::cerr << '\n';
    writeTrajectory(out, spec, result);
    if (eventsPath)
        writeEvents(*eventsPath, result.events);
    int points = 0, jumps = 0;
    for (const auto& e : result.events)
        (e.type == ChangeType::Point ? points : jumps)++;
    std::cout << "strain: " << toString(spec.protocol) << " at fixed " << toString(spec.ensemble)
              << ", " << name << " " << start << " -> " << protocol.strain() << ", "
              << result.records.size() - 1 << " steps, " << result.minimizations
              << " minimizations, " << points << " point and " << jumps << " jump changes; wrote "
              << out << (eventsPath ? " and " + *eventsPath : "") << '\n';
    if (result.cancelled) {
        std::cerr << "strain: interrupted; the steps computed so far are written\n";
        return Interrupted;
    }
    if (!result.stopReason.empty()) {
        std::cerr << "strain: stopped early: " << result.stopReason << '\n';
        return NotConverged;
    }
    return Ok;
}

} // namespace

int strainCommand(const std::vector<std::string>& args) {
    Arguments a("strain", args, {"adaptive", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help;
        return Ok;
    }
    const auto out = a.text("o");
    const auto precisionName = a.text("precision");
    if (a.positional().size() != 1 || !out)
        throw UsageError("strain: give one input file and -o TRAJ.h5 (see --help)");
    const std::string in = a.positional()[0];
    packingFormatOf(in);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(in);
    Interrupt::install();
    return withPrecision(precision, [&](auto zero) { return strain<decltype(zero)>(a, in, *out); });
}

} // namespace jamscope::cli
