#include "io/PackingFile.hpp"
#include "Error.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/H5mdFile.hpp"
#include <cctype>
#include <filesystem>

namespace jamscope {

PackingFormat packingFormatOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".h5" || ext == ".h5md" || ext == ".hdf5")
        return PackingFormat::H5md;
    if (ext == ".xyz" || ext == ".extxyz")
        return PackingFormat::ExtendedXyz;
    throw BadInput("'" + path + "': unknown packing file extension '" + ext +
                   "'; valid ones are .h5, .h5md, .hdf5 (H5MD) and .xyz, .extxyz (extended XYZ)");
}

Precision packingFilePrecision(const std::string& path) {
    return packingFormatOf(path) == PackingFormat::H5md ? h5mdPrecision(path)
                                                        : extendedXyzPrecision(path);
}

template <class Real>
Packing<Real> readPacking(const std::string& path) {
    return packingFormatOf(path) == PackingFormat::H5md ? readH5md<Real>(path)
                                                        : readExtendedXyz<Real>(path);
}

template <class Real>
void writePacking(const std::string& path, const Packing<Real>& p) {
    if (packingFormatOf(path) == PackingFormat::H5md)
        writeH5md(path, p);
    else
        writeExtendedXyz(path, p);
}

template Packing<double> readPacking(const std::string&);
template Packing<long double> readPacking(const std::string&);
template void writePacking(const std::string&, const Packing<double>&);
template void writePacking(const std::string&, const Packing<long double>&);

} // namespace jamscope
