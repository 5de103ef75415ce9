#include "io/PackingFile.hpp"
#include "Error.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/H5mdFile.hpp"
#include "io/LammpsDataFile.hpp"
#include "io/LammpsDumpFile.hpp"
#include "io/TrajectoryFile.hpp"
#include "io/VtpFile.hpp"
#include "session/StoredFrame.hpp"

namespace jamscope {

PackingFormat packingFormatOf(const std::string& path) {
    const FileFormat f = fileFormatOf(path);
    if (!readsPacking(f) && !writesPacking(f))
        throw BadInput("'" + path + "': a " + formatName(f) +
                       " file holds no packing; packing files are .h5, .h5md, .hdf5 (H5MD), "
                       ".xyz, .extxyz (extended XYZ), .data, .lmp (LAMMPS data), .dump, "
                       ".lammpstrj (LAMMPS dump, read only) and .vtp (VTK, written only)");
    return f;
}

Precision packingFilePrecision(const std::string& path) {
    switch (packingFormatOf(path)) {
    case FileFormat::H5md:
        return h5mdPrecision(path);
    case FileFormat::ExtendedXyz:
        return extendedXyzPrecision(path);
    case FileFormat::LammpsData:
        return lammpsDataPrecision(path);
    default:
        return Precision::Double;
    }
}

template <class Real>
Packing<Real> readPacking(const std::string& path, const PackingReadOptions& options) {
    const FileFormat f = packingFormatOf(path);
    switch (f) {
    case FileFormat::H5md:
        if (isTrajectoryFile(path))
            return readTrajectoryFrame<Real>(path, options.frame);
        frameIndex(path, options.frame, 1);
        return readH5md<Real>(path);
    case FileFormat::ExtendedXyz:
        return readExtendedXyzFrame<Real>(path, options.frame);
    case FileFormat::LammpsData:
        frameIndex(path, options.frame, 1);
        return readLammpsData<Real>(path, options.lammps);
    case FileFormat::LammpsDump:
        return readLammpsDump<Real>(path, options.frame, options.lammps);
    default:
        throw BadInput("'" + path + "': Jamscope writes " + formatName(f) +
                       " files for other tools but does not read them; read the .h5 or .xyz "
                       "file they were made from");
    }
}

template <class Real>
void writePacking(const std::string& path, const Packing<Real>& p) {
    const FileFormat f = packingFormatOf(path);
    switch (f) {
    case FileFormat::H5md:
        writeH5md(path, p);
        return;
    case FileFormat::ExtendedXyz:
        writeExtendedXyz(path, p);
        return;
    case FileFormat::LammpsData:
        writeLammpsData(path, p);
        return;
    case FileFormat::Vtp:
        try {
            p.validate();
        } catch (const BadInput& e) {
            throw BadInput("not writing '" + path + "': " + e.what());
        }
        writeVtp(path, stateFrame(p, ProtocolSpec{}, 0));
        return;
    default:
        throw BadInput("'" + path + "': Jamscope reads " + formatName(f) +
                       " files but does not write them; write a LAMMPS data file (.data, .lmp)");
    }
}

template Packing<double> readPacking(const std::string&, const PackingReadOptions&);
template Packing<long double> readPacking(const std::string&, const PackingReadOptions&);
template void writePacking(const std::string&, const Packing<double>&);
template void writePacking(const std::string&, const Packing<long double>&);

} // namespace jamscope
