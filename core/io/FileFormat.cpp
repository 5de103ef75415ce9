#include "io/FileFormat.hpp"
#include "Error.hpp"
#include "io/TextFile.hpp"
#include <filesystem>
#include <vector>

namespace jamscope {

namespace {

struct Entry {
    FileFormat format;
    const char* name;
    std::vector<const char*> extensions;
    bool reads, writes; ///< a packing
};

const std::vector<Entry>& table() {
    static const std::vector<Entry> t = {
        {FileFormat::H5md, "H5MD", {".h5", ".h5md", ".hdf5"}, true, true},
        {FileFormat::ExtendedXyz, "extended XYZ", {".xyz", ".extxyz"}, true, true},
        {FileFormat::LammpsData, "LAMMPS data", {".data", ".lmp"}, true, true},
        {FileFormat::LammpsDump, "LAMMPS dump", {".dump", ".lammpstrj"}, true, false},
        {FileFormat::Vtp, "VTK XML PolyData", {".vtp"}, false, true},
        {FileFormat::Pvd, "ParaView collection", {".pvd"}, false, false},
        {FileFormat::Csv, "CSV", {".csv"}, false, false},
        {FileFormat::Json, "JSON", {".json"}, false, false},
    };
    return t;
}

const Entry& entry(FileFormat f) {
    for (const Entry& e : table())
        if (e.format == f)
            return e;
    return table().front();
}

std::string join(const std::vector<const char*>& extensions) {
    std::string out;
    for (const char* x : extensions)
        out += (out.empty() ? "" : ", ") + std::string(x);
    return out;
}

} // namespace

FileFormat fileFormatOf(const std::string& path) {
    const std::string ext = text::lower(std::filesystem::path(path).extension().string());
    for (const Entry& e : table())
        for (const char* x : e.extensions)
            if (ext == x)
                return e.format;
    std::string known;
    for (const Entry& e : table())
        known += std::string(known.empty() ? "" : "; ") + join(e.extensions) + " (" + e.name + ")";
    throw BadInput("'" + path + "': unknown file extension '" + ext + "'; valid ones are " + known);
}

std::string formatName(FileFormat f) {
    return entry(f).name;
}

std::string extensionsOf(FileFormat f) {
    return join(entry(f).extensions);
}

bool readsPacking(FileFormat f) {
    return entry(f).reads;
}

bool writesPacking(FileFormat f) {
    return entry(f).writes;
}

std::size_t frameIndex(const std::string& path, long frame, std::size_t count) {
    const long n = static_cast<long>(count);
    if (frame >= n || frame < -n)
        throw BadInput("'" + path + "': no frame " + std::to_string(frame) + ": the file has " +
                       std::to_string(count) + (count == 1 ? " frame" : " frames") +
                       (count == 0 ? ""
                                   : " (0 to " + std::to_string(n - 1) + ", or -" +
                                         std::to_string(n) + " to -1 from the end)"));
    return static_cast<std::size_t>(frame < 0 ? n + frame : frame);
}

} // namespace jamscope
