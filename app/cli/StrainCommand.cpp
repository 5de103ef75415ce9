#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "protocols/Preset.hpp"
#include "protocols/StrainRun.hpp"
#include "io/EventsFile.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include <chrono>
#include <cmath>
#include <iostream>
#include <optional>
#include <unistd.h>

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
(JSON list); --final also writes the last state as a packing. Ctrl-C stops the run and writes
everything computed so far. Presets are the paper's example systems (resources/presets).
Default tolerance: 1e-14 at fixed phi, 1e-13 at fixed pressure (the paper's).
)";

template <class Real>
int strain(Arguments& a, const std::string& in, const std::string& out,
           const std::optional<Preset>& preset) {
    ProtocolSpec spec;
    spec.protocol = preset ? preset->protocol : Protocol::Shear;
    spec.ensemble = preset ? preset->ensemble : Ensemble::FixedPhi;
    if (const auto name = a.text("protocol"))
        spec.protocol = parseProtocol(*name);
    if (const auto name = a.text("ensemble"))
        spec.ensemble = parseEnsemble(*name);
    std::optional<double> pressure = a.real("pressure", 0, 1);
    if (!pressure && preset && preset->ensemble == Ensemble::FixedPressure &&
        spec.ensemble == Ensemble::FixedPressure)
        pressure = preset->pressure;
    RunSettings run;
    std::optional<double> to = a.real("to", -1e6, 1e6);
    if (!to && preset)
        to = preset->to;
    if (!to)
        throw UsageError("strain: --to Q (the final strain) is required");
    run.target = *to;
    run.adaptive = a.flag("adaptive");
    const auto step = a.real("step", 1e-15, 1);
    if (step && run.adaptive)
        throw UsageError("strain: give --step or --adaptive, not both");
    run.step = step.value_or(preset ? preset->step : 1e-4);
    run.refine = a.real("refine", 1e-15, 1e-7).value_or(1e-9);
    spec.minimizer.tolerance = a.real("tol", 0, 1).value_or(paperTolerance(spec.ensemble));
    const auto eventsPath = a.text("events");
    const auto finalPath = a.text("final");
    a.finish();
    if (finalPath)
        packingFormatOf(*finalPath);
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
    // On a terminal one line rewritten at most ten times a second; in a log one line per 10%.
    const bool terminal = isatty(STDERR_FILENO);
    auto last = std::chrono::steady_clock::now();
    int lastDecile = 0;
    callbacks.onStep = [&](const StateRecord<Real>& r, const Packing<Real>&) {
        const double done = run.target == start ? 1 : (r.strain - start) / (run.target - start);
        const auto now = std::chrono::steady_clock::now();
        const int decile = static_cast<int>(10 * done);
        if (terminal ? now - last < std::chrono::milliseconds(100) : decile == lastDecile)
            return;
        last = now;
        lastDecile = decile;
        std::cerr << (terminal ? "\r" : "") << "strain: " << name << " = " << r.strain << " ("
                  << int(100 * done) << "%), contacts " << r.contacts << "/" << r.contactsIso
                  << (terminal ? "   " : "\n") << std::flush;
    };
    callbacks.onEvent = [&](const ContactChange& e) {
        std::cerr << (terminal ? "\r" : "") << "strain: " << toString(e.type) << " change at "
                  << name << " = " << e.strain << " (+" << e.added.size() << " -"
                  << e.removed.size() << " contacts)" << std::string(terminal ? 20 : 0, ' ')
                  << '\n';
    };
    const RunResult<Real> result = runStrain(protocol, run, callbacks);
    if (terminal)
        std::cerr << '\n';
    writeTrajectory(out, spec, result);
    if (eventsPath)
        writeEvents(*eventsPath, result.events);
    if (finalPath)
        writePacking(*finalPath, protocol.state());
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
    Arguments a("strain", args, {"adaptive", "list-presets", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help;
        return Ok;
    }
    if (a.flag("list-presets")) {
        for (const auto& name : presetNames()) {
            const Preset p = loadPreset(name);
            std::cout << name << std::string(name.size() < 16 ? 16 - name.size() : 1, ' ')
                      << p.title << " [figure " << p.figure << "]\n    " << p.description << '\n';
        }
        return Ok;
    }
    const auto out = a.text("o");
    const auto precisionName = a.text("precision");
    std::optional<Preset> preset;
    if (const auto name = a.text("preset"))
        preset = loadPreset(*name);
    if (a.positional().size() != (preset ? 0u : 1u) || !out)
        throw UsageError("strain: give one input file (or --preset NAME) and -o TRAJ.h5 (see "
                         "--help)");
    const std::string in = preset ? preset->packingPath : a.positional()[0];
    packingFormatOf(in);
    packingFormatOf(*out);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(in);
    Interrupt::install();
    return withPrecision(precision,
                         [&](auto zero) { return strain<decltype(zero)>(a, in, *out, preset); });
}

} // namespace jamscope::cli
