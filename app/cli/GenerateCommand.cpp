#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "OutputFiles.hpp"
#include "Progress.hpp"
#include "generation/HexagonalCrystal.hpp"
#include "generation/JammingGenerator.hpp"
#include "io/Json.hpp"
#include "io/PackingFile.hpp"
#include "packing/Interaction.hpp"
#include <iostream>

namespace jamscope::cli {

namespace {

const char* help = R"(Usage:
  jamscope-cli generate --n N --eta ETA --alpha ALPHA --seed SEED (--phi PHI | --pressure P)
                        [--precision double|long] [--tol T] -o FILE [--json]
  jamscope-cli generate --crystal --nx NX --ny NY --phi PHI [--alpha ALPHA] [--seed SEED]
                        [--precision double|long] -o FILE [--json]

Disordered packings follow the paper: random positions at phi0 = 0.1 in a square box, quasistatic
compression in steps of 1e-3 with minimization, to the target packing fraction or pressure (the
last step refined, then the enthalpy U + p A relaxed at the target with the box free). The final
state is minimized to sum_i |f_i| < T (default 1e-14) and its pressure checked: exit 3 if p is not
within 1e-3 relative of the target (output written). For alpha < 2 the packing is compressed with
alpha = 2 and its exponent then lowered step by step; there the stiffness of weak contacts raises
the rounding floor of sum_i |f_i| (about 1e-13 at alpha = 1.5, N = 64), which is then the default
tolerance (exit 0 at the floor; an explicit --tol is enforced), and pressures whose overlaps
p^(1/(alpha-1)) the precision cannot resolve are refused. The hexagonal crystal has
nx x ny disks (ny even), aspect Ly/Lx = (ny/nx) sqrt(3)/2, eta = 0 and delta_i drawn from the seed
so that eta can grow.

Defaults: --n 64 --eta 0.2 --alpha 2 --seed 1 --pressure 1e-4 --tol 1e-14 --precision long
(long double is needed for 1e-14 beyond N ~ 16; DESIGN.md section 2).
FILE: .h5 (H5MD), .xyz (extended XYZ), .data (LAMMPS data, with the contacts as bonds) or .vtp
(VTK XML for ParaView).
)";

template <class Real>
int generate(Arguments& a, const std::string& out, bool json) {
    OutputFiles outputs("generate");
    Packing<Real> p;
    MinimizationReport report;
    double pressure = 0;
    std::optional<double> targetPressure;
    bool targetReached = true;
    // For alpha < 2 without --tol, the rounding floor is the tolerance (see the help).
    bool floorAccepted = false;
    int compressionSteps = 0;
    const double alpha = a.real("alpha", Range::openBelow(1, 100)).value_or(2.0);
    const auto seed = static_cast<std::uint64_t>(a.integer("seed", 0, 1L << 62).value_or(1));
    if (a.flag("crystal")) {
        CrystalSpec c;
        c.nx = static_cast<int>(a.integer("nx", 1, 10000).value_or(4));
        c.ny = static_cast<int>(a.integer("ny", 2, 10000).value_or(4));
        const auto phi = a.real("phi", Range::open(0, 2.5));
        if (!phi)
            throw UsageError("generate: --crystal needs --phi");
        c.phi = *phi;
        c.alpha = alpha;
        c.seed = seed;
        a.finish();
        outputs.add("-o", out, OutputFiles::Kind::Packing);
        p = hexagonalCrystal<Real>(c);
        Vector<Real> f;
        Interaction<Real> interaction;
        report.energy = static_cast<double>(interaction.forces(p, f));
        report.forceBalance = static_cast<double>(forceBalance(f));
        report.status = MinimizationStatus::Converged;
    } else {
        JammingSpec s;
        s.n = static_cast<int>(a.integer("n", 1, 10000000).value_or(64));
        s.eta = a.real("eta", Range::openAbove(0, 2)).value_or(0.2);
        s.alpha = alpha;
        s.seed = seed;
        if (const auto phi = a.real("phi", Range::open(s.phi0, 1.5)))
            s.phi = *phi;
        if (const auto pr = a.real("pressure", Range::open(0, 1)))
            s.pressure = *pr;
        if (!s.phi && !s.pressure)
            s.pressure = 1e-4; // the built-in default: just above jamming, as in the paper
        const auto tol = a.real("tol", Range::openBelow(0, 1));
        s.minimizer.tolerance = tol.value_or(1e-14);
        floorAccepted = !tol && alpha < 2;
        s.minimizer.cancel = Interrupt::flag();
        a.finish();
        s.validate();
        outputs.add("-o", out, OutputFiles::Kind::Packing);
        Progress progress;
        JammingResult<Real> r = generateJammed<Real>(s, [&](const JammingProgress& g) {
            progress.status("generate: phi = " + numberText(g.phi) +
                                ", p = " + numberText(g.pressure),
                            g.step % 100 == 0);
        });
        progress.finish();
        p = std::move(r.packing);
        report = r.report;
        pressure = r.pressure;
        compressionSteps = r.compressionSteps;
        targetPressure = s.pressure;
        targetReached = r.targetReached;
        if (report.status == MinimizationStatus::Cancelled)
            throw jamscope::Cancelled("generate: interrupted");
    }
    outputs.write(out, [&](const std::string& file) { writePacking(file, p); });
    outputs.commit();
    JsonObject o;
    o.text("file", out)
        .number("N", p.size())
        .number("phi", p.packingFraction())
        .number("pressure", pressure)
        .boolean("target_reached", targetReached)
        .text("precision", toString(precisionOf<Real>()))
        .text("status", toString(report.status))
        .number("force_balance", report.forceBalance)
        .number("fire_steps", report.fireSteps)
        .number("newton_steps", report.newtonSteps)
        .number("compression_steps", compressionSteps)
        .number("seconds", report.seconds);
    if (json) {
        std::cout << o.str() << '\n';
    } else {
        std::cout << "generated " << out << ": N = " << p.size()
                  << ", phi = " << static_cast<double>(p.packingFraction()) << ", status "
                  << toString(report.status) << ", sum|f| = " << report.forceBalance << '\n';
    }
    if (!targetReached) {
        std::cerr << "generate: the final state has p = " << pressure << ", not within 1e-3 of the "
                  << "target " << *targetPressure << " (output written)\n";
        return NotConverged;
    }
    if (floorAccepted && report.status == MinimizationStatus::PrecisionFloor) {
        std::cerr << "generate: note: sum|f| = " << report.forceBalance
                  << " is the rounding floor at alpha < 2 (about " << report.floorEstimate
                  << "); give --tol to require a value\n";
        return Ok;
    }
    if (!report.converged()) {
        std::cerr << "generate: warning: the final minimization stopped with status '"
                  << toString(report.status) << "' at sum|f| = " << report.forceBalance
                  << " (rounding floor about " << report.floorEstimate << ")"
                  << (precisionOf<Real>() == Precision::Double ? "; --precision long reaches lower"
                                                               : "")
                  << '\n';
        return NotConverged;
    }
    return Ok;
}

} // namespace

int generateCommand(const std::vector<std::string>& args) {
    Arguments a("generate", args, {"crystal", "json", "help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help;
        return Ok;
    }
    const auto out = a.text("o");
    if (!out)
        throw UsageError("generate: -o FILE is required");
    const bool json = a.flag("json");
    const Precision precision = parsePrecision(a.text("precision").value_or("long"));
    Interrupt::install();
    return withPrecision(precision,
                         [&](auto zero) { return generate<decltype(zero)>(a, *out, json); });
}

} // namespace jamscope::cli
