#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include "InputOptions.hpp"
#include "OutputFiles.hpp"
#include "io/CsvFile.hpp"
#include "io/EventsFile.hpp"
#include "io/ExtendedXyzTrajectory.hpp"
#include "io/PackingFile.hpp"
#include "io/PvdFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "session/StoredFrame.hpp"
#include <iostream>
#include <optional>

namespace jamscope::cli {

namespace {

const char* help =
    R"(Usage: jamscope-cli convert IN [OUT] [--frame K] [--events EVENTS.json|EVENTS.csv]
                            [--precision double|long] [--type-diameter T:D,...]

Converts between the formats below, each known by its extension (docs/formats.md):

  IN   .h5 .h5md .hdf5    an H5MD packing, or an H5MD trajectory (jamscope-cli strain, the app)
       .xyz .extxyz       extended XYZ, one frame or several
       .data .lmp         a LAMMPS data file
       .dump .lammpstrj   a LAMMPS text dump
  OUT  .h5 .xyz .data     a packing: IN's state, or state K of a file of several (--frame K;
       .vtp               the default is the last); .vtp is VTK XML for ParaView, with the contacts
       .xyz               of a trajectory: every frame (multi-frame extended XYZ: OVITO, ASE)
       .pvd               of a trajectory: a ParaView series, OUT.pvd and the folder OUT/ of .vtp
                          files (OUT/OUT_000000.vtp, ...), the strain as the time
       .csv               of a trajectory: the observables of every step, one row each
  --events FILE           of a trajectory: its contact changes as JSON or CSV; OUT may then be
                          left out

Refused: .dump as OUT (Jamscope reads LAMMPS dumps and writes data files); .vtp, .pvd, .csv or
.json as IN (written for other tools); .pvd, .csv or --events from anything but a trajectory, or
with --frame. Every value is kept bit for bit in the file's precision unless --precision is given
(.vtp files hold doubles); LAMMPS data files keep what LAMMPS cannot hold in comments that Jamscope
reads back. OUT may not be IN.
)";

struct Request {
    std::string in;
    std::optional<std::string> out, events;
    PackingReadOptions input;
    bool frameGiven = false;
};

/// The format of OUT if its extension is known (OutputFiles reports the others).
std::optional<FileFormat> outFormat(const Request& r) {
    try {
        return r.out ? std::optional(fileFormatOf(*r.out)) : std::nullopt;
    } catch (const BadInput&) {
        return std::nullopt;
    }
}

/// Refuses what cannot be done before anything is read.
void checkRequest(const Request& r, bool trajectory) {
    const auto f = outFormat(r);
    const bool series = f == FileFormat::Pvd || f == FileFormat::Csv;
    if (!trajectory && (series || r.events))
        throw UsageError("convert: " + (series ? formatName(*f) + " OUT" : "--events") +
                         " is written from an H5MD trajectory, and '" + r.in +
                         "' holds packings; write .h5, .xyz, .data or .vtp" +
                         (series ? " (or use 'measure --json' for its observables)" : ""));
    if (series && r.frameGiven)
        throw UsageError("convert: --frame picks one state, and a " + formatName(*f) +
                         " OUT holds every step; write the state as .vtp or .h5");
}

template <class Real>
void writeSeries(OutputFiles& outputs, const Request& r, const Trajectory<Real>& t) {
    const std::string& out = *r.out;
    switch (fileFormatOf(out)) {
    case FileFormat::Pvd: {
        std::string collection;
        outputs.write(pvdFolder(out), [&](const std::string& folder) {
            collection = writePvdFrames(folder, t.frames.size(),
                                        [&](std::size_t k) { return trajectoryFrame(t, k); });
        });
        outputs.write(out, [&](const std::string& file) { writeFileAtomically(file, collection); });
        break;
    }
    case FileFormat::Csv:
        outputs.write(out, [&](const std::string& file) { writeObservablesCsv(file, t); });
        break;
    default: // multi-frame extended XYZ
        outputs.write(out, [&](const std::string& file) { writeExtendedXyzTrajectory(file, t); });
    }
    std::cout << "convert: wrote the " << t.frames.size() << " frames of " << r.in << " to " << out
              << '\n';
}

template <class Real>
void convertTrajectory(OutputFiles& outputs, const Request& r) {
    const Trajectory<Real> t = readTrajectory<Real>(r.in);
    if (r.events) {
        if (!t.hasEvents)
            throw BadInput("convert: '" + r.in +
                           "' was written before trajectories stored their events; the strain "
                           "command's --events file has them");
        outputs.write(*r.events, [&](const std::string& file) {
            if (fileFormatOf(file) == FileFormat::Csv)
                writeEventsCsv(file, t.protocol, t.ensemble, t.events);
            else
                writeEvents(file, t.events);
        });
        std::cout << "convert: wrote the " << t.events.size()
                  << (t.events.size() == 1 ? " event" : " events") << " of " << r.in << " to "
                  << *r.events << '\n';
    }
    if (!r.out)
        return;
    const FileFormat f = fileFormatOf(*r.out);
    if (f == FileFormat::Pvd || f == FileFormat::Csv ||
        (f == FileFormat::ExtendedXyz && !r.frameGiven)) {
        writeSeries(outputs, r, t);
        return;
    }
    const std::size_t k = frameIndex(r.in, r.input.frame, t.frames.size());
    outputs.write(*r.out, [&](const std::string& file) { writePacking(file, t.frames[k]); });
    std::cout << "convert: wrote frame " << k << " of " << r.in << " (frames 0 to "
              << t.frames.size() - 1 << ") to " << *r.out << '\n';
}

template <class Real>
void convert(OutputFiles& outputs, const Request& r, bool trajectory) {
    if (trajectory) {
        convertTrajectory<Real>(outputs, r);
    } else {
        const Packing<Real> p = readPacking<Real>(r.in, r.input);
        outputs.write(*r.out, [&](const std::string& file) { writePacking(file, p); });
    }
    outputs.commit();
}

} // namespace

int convertCommand(const std::vector<std::string>& args) {
    Arguments a("convert", args, {"help", "h"});
    if (a.flag("help") || a.flag("h")) {
        std::cout << help << '\n' << inputOptionsHelp;
        return Ok;
    }
    const auto precisionName = a.text("precision");
    Request r;
    r.events = a.text("events");
    const auto positional = a.positional();
    if (positional.empty() || positional.size() > 2 || (positional.size() == 1 && !r.events))
        throw UsageError("convert: give IN and OUT, or IN and --events FILE (see --help)");
    r.in = positional[0];
    if (positional.size() == 2)
        r.out = positional[1];
    r.frameGiven = a.text("frame").has_value();
    r.input = inputOptions(a, r.in);
    a.finish();

    const FileFormat inFormat = packingFormatOf(r.in);
    if (!readsPacking(inFormat))
        throw UsageError("convert: IN '" + r.in + "' is " + formatName(inFormat) +
                         ", which Jamscope writes for other tools but does not read");
    const bool trajectory = inFormat == FileFormat::H5md && isTrajectoryFile(r.in);
    checkRequest(r, trajectory);
    OutputFiles outputs("convert");
    outputs.input("the input IN", r.in);
    if (r.out) {
        // A series' frames are staged first, so that they are in place before the collection.
        if (outFormat(r) == FileFormat::Pvd)
            outputs.addFolder("OUT's frame folder", pvdFolder(*r.out));
        outputs.add("OUT", *r.out,
                    trajectory ? OutputFiles::Kind::Series : OutputFiles::Kind::Packing);
    }
    if (r.events)
        outputs.add("--events", *r.events, OutputFiles::Kind::Events);
    const Precision precision =
        precisionName ? parsePrecision(*precisionName) : packingFilePrecision(r.in);
    withPrecision(precision, [&](auto zero) {
        convert<decltype(zero)>(outputs, r, trajectory);
        return 0;
    });
    return Ok;
}

} // namespace jamscope::cli
