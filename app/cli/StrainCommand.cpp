#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "InputOptions.hpp"
#include "OutputFiles.hpp"
#include "Progress.hpp"
#include "io/CsvFile.hpp"
#include "io/EventsFile.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "protocols/Preset.hpp"
#include "protocols/StrainRun.hpp"
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli strain (IN | --preset NAME) [--protocol shear|poly|compress]
                           [--ensemble phi|pressure] [--pressure P] [--to Q]
                           [--step D | --adaptive] [--refine TOL] [--tol T]
                           [--precision double|long] -o TRAJ.h5
                           [--events EVENTS.json|EVENTS.csv] [--final FILE] [--frame K]
                           [--type-diameter T:D,...]
       jamscope-cli strain --list-presets

Applies a quasistatic deformation to the packing in IN (the paper's Sec. II): each step is the
affine map followed by minimization of U (fixed phi) or H = U + p_t A (fixed pressure, p_t from
--pressure, or the packing's own pressure if omitted). The strain is gamma (shear), eta
(polydispersity) or phi (compression, fixed phi only); --to is the final strain, which may be
below the start (strain reversal), and the run ends exactly there. --step D takes uniform steps
(default 1e-4); a step too small to change the strain at the precision used is refused. --adaptive
grows the step while the contact network is unchanged and the linear-response prediction holds,
and cuts it at events. Every contact change is located by bisection to a bracket of TOL (default
1e-9, at most 1e-7; down to 1e-12 or the precision floor) and classified as a point or jump change
(see docs/events.md). Writes the trajectory (H5MD: positions, observables per step and the events) and
the events for other tools (a JSON list, or CSV by extension); --final also writes the last state
as a packing. IN may be a trajectory: the run starts from its last state (or --frame K).

Defaults: --protocol shear, --ensemble phi (a preset brings its own protocol, ensemble, pressure,
--to and --step; options given override them). --to is required without a preset.
Default tolerance: 1e-14 at fixed phi, 1e-13 at fixed pressure (the paper's).

The outputs are checked before the run (file names, not folders; folders that take them; none
naming IN or another output) and written all or nothing, when the run ends. Ctrl-C or SIGTERM
stops the run and writes every step computed so far (exit code 130).

Presets are the paper's example systems (resources/presets). --list-presets lists each valid one;
an invalid preset file is reported on stderr with its error, and the exit code is then 2.
)";

const Range pressureRange = Range::open(0, 1);
const Range targetRange = Range::closed(-1e6, 1e6);
const Range stepRange = Range::closed(1e-15, 1);

/// A preset's value, checked as the option that would override it is.
double presetValue(const Preset& preset, const std::string& option, const Range& range,
                   double value) {
    if (!range.contains(value)) {
        const std::string file =
            (std::filesystem::path(presetFolder()) / (preset.name + ".preset")).string();
        throw UsageError(rangeMessage("strain", option, range, numberText(value)) + " (from '" +
                         option + "' in the preset " + file + ")");
    }
    return value;
}

/// What the options (and the preset) ask for, checked before any file is read.
struct StrainOptions {
    ProtocolSpec spec;
    RunSettings run;
    std::optional<double> pressure; ///< else the packing's own
    std::optional<std::string> events, final;
};

StrainOptions parseOptions(Arguments& a, const std::optional<Preset>& preset) {
    StrainOptions o;
    ProtocolSpec& spec = o.spec;
    spec.protocol = preset ? preset->protocol : Protocol::Shear;
    spec.ensemble = preset ? preset->ensemble : Ensemble::FixedPhi;
    if (const auto name = a.text("protocol"))
        spec.protocol = parseProtocol(*name);
    if (const auto name = a.text("ensemble"))
        spec.ensemble = parseEnsemble(*name);
    o.pressure = a.real("pressure", pressureRange);
    if (!o.pressure && preset && preset->ensemble == Ensemble::FixedPressure &&
        spec.ensemble == Ensemble::FixedPressure)
        o.pressure = presetValue(*preset, "pressure", pressureRange, preset->pressure);
    if (o.pressure && spec.ensemble != Ensemble::FixedPressure)
        throw UsageError("strain: --pressure needs --ensemble pressure");
    std::optional<double> to = a.real("to", targetRange);
    if (!to && preset)
        to = presetValue(*preset, "to", targetRange, preset->to);
    if (!to)
        throw UsageError("strain: --to Q (the final strain) is required");
    o.run.target = *to;
    o.run.adaptive = a.flag("adaptive");
    const auto step = a.real("step", stepRange);
    if (step && o.run.adaptive)
        throw UsageError("strain: give --step or --adaptive, not both");
    o.run.step = step     ? *step
                 : preset ? presetValue(*preset, "step", stepRange, preset->step)
                          : 1e-4;
    o.run.refine = a.real("refine", Range::closed(1e-15, 1e-7)).value_or(1e-9);
    spec.minimizer.tolerance =
        a.real("tol", Range::openBelow(0, 1)).value_or(paperTolerance(spec.ensemble));
    o.events = a.text("events");
    o.final = a.text("final");
    a.finish();
    spec.minimizer.cancel = Interrupt::flag();
    o.run.cancel = Interrupt::flag();
    return o;
}

/// Refuses, before the first step, a run that cannot end: a step that cannot change the strain at
/// this precision, or more uniform steps than the run allows.
void checkRun(const RunSettings& run, double start, int digits) {
    run.validate(start, digits);
    const double steps = std::ceil(std::abs(run.target - start) / run.step);
    if (!run.adaptive && steps > static_cast<double>(run.maxSteps))
        throw UsageError("strain: the run from " + numberText(start) + " to " +
                         numberText(run.target) + " in steps of " + numberText(run.step) +
                         " would take " + numberText(steps) + " steps, more than the limit of " +
                         numberText(static_cast<double>(run.maxSteps)) +
                         "; use a larger --step or --adaptive");
}

template <class Real>
double initialPressure(const Packing<Real>& p) {
    Interaction<Real> interaction;
    return static_cast<double>(virialPressure(interaction.contacts(p), p.alpha, p.box.area()));
}

/// Reports the run on stderr: a status line per step (a milestone at the first step and at each
/// tenth of the way) and a line per contact change.
template <class Real>
RunCallbacks<Real> reportTo(Progress& progress, const std::string& name, double start,
                            double target) {
    RunCallbacks<Real> callbacks;
    callbacks.onStep = [&progress, name, start, target, steps = 0L, tenth = 0, previous = start](
                           const StateRecord<Real>& r, const Packing<Real>&) mutable {
        ++steps;
        const double done = target == start ? 1 : (r.strain - start) / (target - start);
        const int nowTenth = static_cast<int>(std::floor(10 * done + 1e-6));
        progress.status("strain: " + name + " = " + numberText(r.strain) + " (" +
                            std::to_string(static_cast<int>(std::floor(100 * done + 1e-6))) +
                            "%), step " + std::to_string(steps) + " of " +
                            numberText(r.strain - previous) + ", contacts " +
                            std::to_string(r.contacts) + "/" + std::to_string(r.contactsIso),
                        steps == 1 || nowTenth != tenth);
        tenth = nowTenth;
        previous = r.strain;
    };
    callbacks.onEvent = [&progress, name](const ContactChange& e) {
        progress.note("strain: " + toString(e.type) + " change at " + name + " = " +
                      numberText(e.strain) + " (+" + std::to_string(e.added.size()) + " -" +
                      std::to_string(e.removed.size()) + " contacts)");
    };
    return callbacks;
}

template <class Real>
int strain(Arguments& a, const std::string& in, const PackingReadOptions& input,
           const std::string& out, const std::optional<Preset>& preset) {
    StrainOptions o = parseOptions(a, preset);
    // Every output is checked and reserved before any work.
    OutputFiles outputs("strain");
    outputs.input(preset ? "the preset's packing" : "the input", in);
    outputs.add("-o", out, OutputFiles::Kind::Trajectory);
    if (o.events)
        outputs.add("--events", *o.events, OutputFiles::Kind::Events);
    if (o.final)
        outputs.add("--final", *o.final, OutputFiles::Kind::Packing);

    const Packing<Real> initial = readPacking<Real>(in, input);
    if (o.spec.ensemble == Ensemble::FixedPressure) {
        o.spec.targetPressure = o.pressure ? *o.pressure : initialPressure(initial);
        if (!(o.spec.targetPressure > 0))
            throw BadInput("strain: the packing has no pressure; give --pressure P");
    }
    QuasistaticProtocol<Real> protocol(initial, o.spec);
    const double start = protocol.strain();
    checkRun(o.run, start, std::numeric_limits<Real>::digits);
    const std::string name = strainName(o.spec.protocol);
    Progress progress;
    const RunResult<Real> result =
        runStrain(protocol, o.run, reportTo<Real>(progress, name, start, o.run.target));
    progress.finish();

    outputs.write(out, [&](const std::string& file) { writeTrajectory(file, o.spec, result); });
    if (o.events)
        outputs.write(*o.events, [&](const std::string& file) {
            if (fileFormatOf(file) == FileFormat::Csv)
                writeEventsCsv(file, o.spec.protocol, o.spec.ensemble, result.events);
            else
                writeEvents(file, result.events);
        });
    if (o.final)
        outputs.write(*o.final,
                      [&](const std::string& file) { writePacking(file, protocol.state()); });
    outputs.commit();
    int points = 0, jumps = 0;
    for (const auto& e : result.events)
        (e.type == ChangeType::Point ? points : jumps)++;
    std::cout << "strain: " << toString(o.spec.protocol) << " at fixed "
              << toString(o.spec.ensemble) << ", " << name << " " << numberText(start) << " -> "
              << numberText(protocol.strain()) << ", " << result.records.size() - 1 << " steps, "
              << result.minimizations << " minimizations, " << points << " point and " << jumps
              << " jump changes; wrote " << out << (o.events ? " and " + *o.events : "")
              << (o.final ? " and " + *o.final : "") << '\n';
    if (result.cancelled) {
        std::cerr << "strain: interrupted; the " << result.records.size() - 1
                  << " steps computed so far are written\n";
        return Interrupted;
    }
    if (!result.stopReason.empty()) {
        std::cerr << "strain: stopped early: " << result.stopReason << '\n';
        return NotConverged;
    }
    return Ok;
}

/// Lists every valid preset; an invalid one is reported with its error and makes the exit code 2.
int listPresets() {
    int code = Ok;
    for (const auto& name : presetNames()) {
        try {
            const Preset p = loadPreset(name);
            std::cout << name << std::string(name.size() < 16 ? 16 - name.size() : 1, ' ')
                      << p.title << " [figure " << p.figure << "]\n    " << p.description << '\n';
        } catch (const BadInput& e) {
            std::cerr << "jamscope-cli strain: skipped the invalid preset '" << name
                      << "': " << e.what() << '\n';
            code = BadUsage;
        }
    }
    return code;
}

} // namespace

int strainCommand(const std::vector<std::string>& args) {
    Arguments a("strain", args, {"adaptive", "list-presets", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << '\n' << inputOptionsHelp;
        return Ok;
    }
    if (a.flag("list-presets"))
        return listPresets();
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
    const PackingReadOptions input = inputOptions(a, in);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(in);
    Interrupt::install();
    return withPrecision(
        precision, [&](auto zero) { return strain<decltype(zero)>(a, in, input, *out, preset); });
}

} // namespace jamscope::cli
