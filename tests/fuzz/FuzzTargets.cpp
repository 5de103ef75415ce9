#include "FuzzTargets.hpp"
#include "Arguments.hpp"
#include "Error.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "packing/Interaction.hpp"
#include "protocols/Preset.hpp"
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <hdf5.h>
#include <unistd.h>

namespace jamscope::fuzz {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void failure(const std::string& what) {
    std::fprintf(stderr, "fuzz target failure: %s\n", what.c_str());
    std::abort();
}

/// A folder of this process for the files the readers open (readers take paths, as the CLI does).
const fs::path& scratch() {
    static const fs::path dir = [] {
        const char* tmp = std::getenv("TMPDIR");
        fs::path d =
            fs::path(tmp && *tmp ? tmp : "/tmp") / ("jamscope-fuzz-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name) {
    const std::string path = (scratch() / name).string();
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out)
        failure("cannot write the input file " + path);
    return path;
}

/// What the engine does first with an accepted packing: its contacts, energy, forces and pressure.
/// A valid packing gives finite numbers; anything else is a reader (or validate) letting through a
/// state the engine cannot represent.
void exercise(const Packing<double>& p) {
    if (p.size() > 4096) // keeps a fuzzing run fast; readers are what is fuzzed
        return;
    Interaction<double> interaction;
    Vector<double> f;
    const auto contacts = interaction.contacts(p);
    const double u = forcesOf(contacts, p.alpha, p.size(), f);
    const double pressure = virialPressure(contacts, p.alpha, p.box.area());
    if (!std::isfinite(u) || !std::isfinite(pressure) || !f.allFinite())
        failure("an accepted packing has a non-finite energy, force or pressure");
}

template <class F>
void refusedOnlyAsBadInput(F&& f) {
    try {
        f();
    } catch (const BadInput&) {
    } catch (const std::exception& e) {
        failure(std::string("not a BadInput: ") + e.what());
    } catch (...) {
        failure("an exception that is not a std::exception");
    }
}

void packingFile(const std::uint8_t* data, std::size_t size, const char* name) {
    const std::string path = writeInput(data, size, name);
    refusedOnlyAsBadInput([&] {
        exercise(readPacking<double>(path));
        // The first state of a file of several, and the file in the other precision.
        exercise(readPacking<double>(path, {0, {}}));
        (void)readPacking<long double>(path);
    });
}

/// Every HDF5 object a reader opened is closed again: one left open (a file HDF5 failed to close)
/// made the library print "infinite loop closing library" and a line of garbage at exit.
void noHdf5ObjectLeftOpen() {
    const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);
    if (open != 0)
        failure(std::to_string(open) + " HDF5 objects left open after reading");
}

void extendedXyz(const std::uint8_t* d, std::size_t n) {
    packingFile(d, n, "input.xyz");
}
void h5mdPacking(const std::uint8_t* d, std::size_t n) {
    packingFile(d, n, "input.h5");
    noHdf5ObjectLeftOpen();
}
void lammpsData(const std::uint8_t* d, std::size_t n) {
    packingFile(d, n, "input.data");
}
void lammpsDump(const std::uint8_t* d, std::size_t n) {
    packingFile(d, n, "input.dump");
}

/// Trajectories with their events (io/TrajectoryEvents): the whole file, then its last frame as a
/// packing, as measure --frame reads it.
void trajectory(const std::uint8_t* data, std::size_t size) {
    const std::string path = writeInput(data, size, "trajectory.h5");
    refusedOnlyAsBadInput([&] {
        const Trajectory<double> t = readTrajectory<double>(path);
        if (t.frames.empty() || t.observables.size() != t.frames.size())
            failure("an accepted trajectory has no frames or a record count unlike its frames'");
        const int n = t.frames.front().size();
        for (const ContactChange& e : t.events) {
            if (e.stepIndex < 1 || e.stepIndex >= static_cast<long>(t.frames.size()))
                failure("an accepted event is at step " + std::to_string(e.stepIndex));
            for (const auto* list : {&e.added, &e.removed})
                for (const PairImage& q : *list)
                    if (q.i < 0 || q.j < 0 || q.i >= n || q.j >= n)
                        failure("an accepted event names a disk that does not exist");
        }
        exercise(t.frames.back());
        exercise(readPacking<double>(path, {0, {}}));
    });
    noHdf5ObjectLeftOpen();
}

void preset(const std::uint8_t* data, std::size_t size) {
    writeInput(data, size, "fuzz.preset");
    refusedOnlyAsBadInput([&] { (void)loadPreset("fuzz", scratch().string()); });
}

/// A command-line value as every kind of option reads it.
void numbers(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    using cli::Range;
    const Range ranges[] = {Range::open(0, 1), Range::closed(1, 100), Range::openAbove(0, 2),
                            Range::openBelow(0, 1e300)};
    for (const Range& r : ranges) {
        try {
            cli::Arguments a("fuzz", {"--x=" + text}, {});
            const auto v = a.real("x", r);
            if (!v || !std::isfinite(*v) || !r.contains(*v))
                failure("a number outside its range was accepted: '" + text + "'");
        } catch (const cli::UsageError&) {
        }
    }
    try {
        cli::Arguments a("fuzz", {"--n=" + text}, {});
        const auto v = a.integer("n", 1, 1000000);
        if (!v || *v < 1 || *v > 1000000)
            failure("an integer outside its range was accepted: '" + text + "'");
    } catch (const cli::UsageError&) {
    }
}

} // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> all = {
        {"xyz", ".xyz", extendedXyz},
        {"h5md", ".h5", h5mdPacking},
        {"trajectory", ".h5", trajectory},
        {"lammps-data", ".data", lammpsData},
        {"lammps-dump", ".dump", lammpsDump},
        {"preset", ".preset", preset},
        {"numbers", "", numbers},
    };
    return all;
}

const Target* findTarget(const std::string& name) {
    for (const Target& t : targets())
        if (name == t.name)
            return &t;
    return nullptr;
}

} // namespace jamscope::fuzz
