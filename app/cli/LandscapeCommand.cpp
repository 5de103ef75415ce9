#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "LandscapeReport.hpp"
#include "OutputFiles.hpp"
#include "io/LandscapeFile.hpp"
#include "io/PackingFile.hpp"
#include "landscape/LandscapePreset.hpp"
#include "landscape/ParallelFor.hpp"
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage:
  jamscope-cli landscape IN|--preset NAME --kind shear|poly --strain A:B:D --phi A:B:D
                         [--below PHI] [--threads K] [--tol T] [--refine W] [--jammed-pressure P]
                         [--precision double|long] [--checkpoint S] [--resume] -o LANDSCAPE.h5
  jamscope-cli landscape --families LANDSCAPE.h5 [--json]
  jamscope-cli landscape --list-presets

Computes the paper's packing fraction-strain landscape (Sec. III C) of the packing in IN: the
packing is brought to phi = PHI below jamming (--below, default the start of --phi), strained
quasistatically at that phi by simple shear (gamma) or polydispersity strain (eta) through the
strain range A:B:D, and from each of these states compressed quasistatically in steps of the phi
range's D up to its end. Every (strain, phi) pair is a cell; each contact change along a column is
located by bisection in phi to W (default 1e-9) and classified point or jump (docs/events.md);
boundaries between columns are typed by the continuity of Sigma, p and the positions. Cells with
p > P (default 1e-12) are jammed; connected regions of one contact network are the families.

Columns run on K threads (default: all cores); the file does not depend on K. Progress goes to
stderr; the file is rewritten every S seconds (default 60) and at the end. Ctrl-C stops the run and
writes the finished columns; --resume continues the file given by -o (other options, if given,
must match it). Presets are the paper's three landscape figures (resources/landscapes); options
given with --preset override its values. --families prints the families of a landscape file, their
networks and neighbours with the type of each shared boundary, the lines of changes and the merge
points of two point-change lines (--json: one JSON object).
Default tolerance: sum_i |f_i| < 1e-14 (the paper's).
)";

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string duration(double s) {
    char b[32];
    if (s < 60)
        std::snprintf(b, sizeof b, "%.0fs", s);
    else if (s < 3600)
        std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
    else
        std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, int(s) % 3600 / 60);
    return b;
}

/// The stderr progress line: rewritten in place on a terminal (at most ten times a second), one
/// line per 10% in a log. Columns and then seams (the crossings between columns) are counted.
class Progress {
public:
    template <class Real>
    explicit Progress(const Landscape<Real>& ls)
        : columns_(ls.spec.strainAxis.count), seams_(static_cast<int>(ls.seams.size())),
          rows_(ls.spec.phiAxis.count), before_(ls.finishedColumns()) {}
    template <class Real>
    void update(const Landscape<Real>& ls) {
        const int columns = ls.finishedColumns(), seams = ls.finishedSeams();
        const bool terminal = isatty(STDERR_FILENO);
        // Columns are most of the work: they count for 90%.
        const double done = (0.9 * columns) / columns_ + (seams_ ? 0.1 * seams / seams_ : 0.1);
        const int decile = static_cast<int>(10 * done);
        if (terminal ? seconds(last_) < 0.1 && done < 1 : decile == decile_)
            return;
        last_ = Clock::now();
        decile_ = decile;
        const double t = seconds(start_);
        const long cells = long(columns - before_) * rows_;
        char b[200];
        std::snprintf(b, sizeof b, "landscape: %d/%d columns, %d/%d seams (%d%%), %.3g ms per cell",
                      columns, columns_, seams, seams_, static_cast<int>(100 * done),
                      cells > 0 ? 1e3 * t / cells : 0.0);
        std::cerr << (terminal ? "\r" : "") << b << (terminal ? "   " : "\n") << std::flush;
    }
    void end() const {
        if (isatty(STDERR_FILENO))
            std::cerr << '\n';
    }
    double elapsed() const { return seconds(start_); }

private:
    int columns_, seams_, rows_, before_;
    int decile_ = -1;
    Clock::time_point start_ = Clock::now(), last_ = start_ - std::chrono::seconds(1);
};

/// What the command line asks for, before the packing is read.
struct Request {
    std::optional<LandscapePreset> preset;
    std::string in, out;
    bool resume = false;
    int threads = 1;
    double checkpoint = 60;
    std::optional<std::string> kind, strain, phi;
    std::optional<double> below, tol, refine, jammedPressure;
};

/// The spec from the preset and the options (options win).
LandscapeSpec specOf(const Request& r) {
    LandscapeSpec s = r.preset ? r.preset->spec : LandscapeSpec{};
    if (!r.preset && (!r.kind || !r.strain || !r.phi))
        throw UsageError("landscape: give --kind, --strain A:B:D and --phi A:B:D (or --preset "
                         "NAME; see --help)");
    if (r.kind)
        s.strain = parseLandscapeKind(*r.kind);
    if (r.strain)
        s.strainAxis = parseAxis(*r.strain, "--strain");
    if (r.phi) {
        s.phiAxis = parseAxis(*r.phi, "--phi");
        if (!r.below)
            s.below = s.phiAxis.start;
    }
    if (r.below)
        s.below = *r.below;
    if (r.tol)
        s.tolerance = *r.tol;
    if (r.refine)
        s.refine = *r.refine;
    if (r.jammedPressure)
        s.jammedPressure = *r.jammedPressure;
    s.validate();
    return s;
}

template <class Real>
bool samePacking(const Packing<Real>& a, const Packing<Real>& b) {
    return a.box == b.box && a.eta == b.eta && a.alpha == b.alpha &&
           a.meanDiameter == b.meanDiameter && a.seed == b.seed &&
           a.positions.size() == b.positions.size() && a.positions == b.positions &&
           a.delta.size() == b.delta.size() && a.delta == b.delta;
}

template <class Real>
LandscapeSummary summaryOf(const std::string& path, const Landscape<Real>& ls) {
    LandscapeSummary s;
    s.path = path;
    s.spec = ls.spec;
    s.finishedColumns = ls.finishedColumns();
    for (const auto& c : ls.columns) {
        if (!c.finished)
            continue;
        for (const auto& e : c.events)
            (e.change.type == ChangeType::Point ? s.pointEvents : s.jumpEvents)++;
        for (const auto& cell : c.cells)
            s.unjammedCells += cell.computed && !cell.jammed ? 1 : 0;
    }
    s.events = s.pointEvents + s.jumpEvents;
    return s;
}

/// The landscape to continue: the file given by -o for --resume (checked against the request),
/// else a new one from the packing.
template <class Real>
Landscape<Real> startOrResume(const Request& r) {
    if (!r.resume) {
        const Packing<Real> source = readPacking<Real>(r.in);
        return prepareLandscape(specOf(r), source, Interrupt::flag());
    }
    Landscape<Real> ls = readLandscape<Real>(r.out).landscape;
    const bool given =
        r.preset || r.kind || r.strain || r.phi || r.below || r.tol || r.refine || r.jammedPressure;
    if (given && specOf(r) != ls.spec)
        throw BadInput("--resume: the options differ from those of '" + r.out + "' (" +
                       toString(ls.spec.strain) + ", strain " + toString(ls.spec.strainAxis) +
                       ", phi " + toString(ls.spec.phiAxis) + "); give the same ones or none");
    if (!r.in.empty() && !samePacking(readPacking<Real>(r.in), ls.source))
        throw BadInput("--resume: '" + r.in + "' is not the source packing of '" + r.out + "'");
    return ls;
}

template <class Real>
int compute(const Request& r, OutputFiles& outputs) {
    Landscape<Real> ls = startOrResume<Real>(r);
    const int before = ls.finishedColumns();
    Progress progress(ls);
    auto lastWrite = Clock::now();
    auto checkpoint = [&](const Landscape<Real>& now) {
        progress.update(now);
        if (seconds(lastWrite) >= r.checkpoint && !now.complete()) {
            writeLandscape(r.out, now, analyzeLandscape(now));
            lastWrite = Clock::now();
        }
    };
    ComputeSettings<Real> settings;
    settings.threads = r.threads;
    settings.cancel = Interrupt::flag();
    settings.onColumn = [&](const Landscape<Real>& now, const ColumnResult<Real>&) {
        checkpoint(now);
    };
    settings.onSeam = [&](const Landscape<Real>& now, const SeamResult&) { checkpoint(now); };
    computeLandscape(ls, settings);
    progress.end();
    const LandscapeAnalysis analysis = analyzeLandscape(ls);
    outputs.write(r.out, [&](const std::string& file) { writeLandscape(file, ls, analysis); });
    outputs.commit();
    const LandscapeSummary s = summaryOf(r.out, ls);
    std::vector<std::string> failures;
    for (const auto& c : ls.columns)
        if (c.finished && !c.stopReason.empty())
            failures.push_back("column " + std::to_string(c.index) + ": " + c.stopReason);
    for (const auto& seam : ls.seams)
        for (const auto& c : seam.crossings)
            if (!c.stopReason.empty())
                failures.push_back("seam " + std::to_string(seam.index) + ", row " +
                                   std::to_string(c.row) + ": " + c.stopReason);
    std::cout << "landscape: " << toString(ls.spec.strain) << ", " << ls.spec.strainAxis.count
              << " x " << ls.spec.phiAxis.count << " cells, " << s.finishedColumns << "/"
              << ls.spec.strainAxis.count << " columns (" << s.finishedColumns - before
              << " computed now in " << duration(progress.elapsed()) << " on " << r.threads
              << (r.threads == 1 ? " thread" : " threads") << "), " << analysis.families.size()
              << " families, " << analysis.lines.size() << " lines, " << analysis.merges.size()
              << " merges, " << s.events << " located changes (" << s.pointEvents << " point, "
              << s.jumpEvents << " jump); wrote " << r.out << '\n';
    if (!ls.complete()) {
        std::cerr << "landscape: interrupted; the " << s.finishedColumns << " finished columns and "
                  << ls.finishedSeams() << " finished seams are written (continue with --resume)\n";
        return Interrupted;
    }
    if (!failures.empty()) {
        std::cerr << "landscape: " << failures.size() << " runs stopped early:";
        for (const auto& f : failures)
            std::cerr << "\n  " << f;
        std::cerr << '\n';
        return NotConverged;
    }
    return Ok;
}

template <class Real>
int families(const std::string& path, bool json) {
    const LandscapeFileContents<Real> f = readLandscape<Real>(path);
    const LandscapeSummary s = summaryOf(path, f.landscape);
    std::cout << (json ? familiesJson(s, f.analysis) + "\n" : familiesText(s, f.analysis));
    return Ok;
}

int listPresets() {
    for (const auto& name : landscapePresetNames()) {
        const LandscapePreset p = loadLandscapePreset(name);
        std::cout << name << std::string(name.size() < 20 ? 20 - name.size() : 1, ' ') << p.title
                  << " [figure " << p.figure << "]\n    " << p.description << '\n';
    }
    return Ok;
}

bool isHdf5Name(const std::string& path) {
    try {
        return packingFormatOf(path) == PackingFormat::H5md;
    } catch (const BadInput&) {
        return false;
    }
}

Request parse(Arguments& a) {
    Request r;
    if (const auto name = a.text("preset"))
        r.preset = loadLandscapePreset(*name);
    r.resume = a.flag("resume");
    r.out = a.text("o").value_or("");
    r.kind = a.text("kind");
    r.strain = a.text("strain");
    r.phi = a.text("phi");
    r.below = a.real("below", Range::open(0, 1.5));
    r.tol = a.real("tol", Range::openBelow(0, 1));
    r.refine = a.real("refine", Range::closed(1e-15, 1e-7));
    r.jammedPressure = a.real("jammed-pressure", Range::openAbove(0, 1));
    r.threads = static_cast<int>(a.integer("threads", 1, 1024).value_or(hardwareThreads()));
    r.checkpoint = a.real("checkpoint", Range::closed(1, 1e6)).value_or(60);
    const auto precision = a.text("precision");
    a.finish();
    const auto positional = a.positional();
    if (positional.size() > 1 || (positional.size() == 1 && r.preset))
        throw UsageError("landscape: give one input packing or --preset NAME (see --help)");
    if (positional.empty() && !r.preset && !r.resume)
        throw UsageError("landscape: give an input packing, --preset NAME or --resume (see "
                         "--help)");
    if (r.out.empty())
        throw UsageError("landscape: -o LANDSCAPE.h5 is required");
    if (!isHdf5Name(r.out))
        throw UsageError("landscape: the output '" + r.out + "' must be an HDF5 file (.h5)");
    r.in = r.preset ? r.preset->packingPath : (positional.empty() ? "" : positional[0]);
    if (!r.in.empty())
        packingFormatOf(r.in);
    if (r.resume && !std::filesystem::exists(r.out))
        throw BadInput("--resume: '" + r.out + "' does not exist (nothing to resume)");
    if (precision && r.resume)
        throw UsageError("landscape: --resume continues in the file's own precision; drop "
                         "--precision");
    return r;
}

} // namespace

int landscapeCommand(const std::vector<std::string>& args) {
    Arguments a("landscape", args, {"resume", "json", "list-presets", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help;
        return Ok;
    }
    if (a.flag("list-presets")) {
        a.finish();
        return listPresets();
    }
    if (const auto path = a.text("families")) {
        const bool json = a.flag("json");
        a.finish();
        if (!a.positional().empty())
            throw UsageError("landscape: --families takes one landscape file and nothing else");
        return withPrecision(landscapePrecision(*path),
                             [&](auto zero) { return families<decltype(zero)>(*path, json); });
    }
    const auto precisionName = a.text("precision");
    Request r = parse(a);
    const Precision precision = r.resume        ? landscapePrecision(r.out)
                                : precisionName ? parsePrecision(*precisionName)
                                                : packingFilePrecision(r.in);
    // The output is checked before any work (a missing folder, the input named as the output);
    // the checkpoints replace it atomically as the run goes, the final write goes through the
    // batch.
    OutputFiles outputs("landscape");
    if (!r.in.empty())
        outputs.input("the input packing", r.in);
    outputs.add("-o", r.out, OutputFiles::Kind::Trajectory);
    Interrupt::install();
    return withPrecision(precision, [&](auto zero) { return compute<decltype(zero)>(r, outputs); });
}

} // namespace jamscope::cli
