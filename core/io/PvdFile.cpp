#include "io/PvdFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/TextFile.hpp"
#include "io/VtpFile.hpp"
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <vector>

namespace jamscope {

namespace {

namespace fs = std::filesystem;

/// NAME_000042.vtp: six digits at least, more when the series is longer.
std::string frameName(const std::string& name, std::size_t k, std::size_t count) {
    const std::size_t width = std::max<std::size_t>(6, std::to_string(count - 1).size());
    const std::string index = std::to_string(k);
    return name + "_" + std::string(width - index.size(), '0') + index + ".vtp";
}

bool isFrameOf(const std::string& name, const std::string& entry) {
    const std::string prefix = name + "_", suffix = ".vtp";
    if (entry.size() <= prefix.size() + suffix.size() ||
        entry.compare(0, prefix.size(), prefix) != 0 ||
        entry.compare(entry.size() - suffix.size(), suffix.size(), suffix) != 0)
        return false;
    for (std::size_t k = prefix.size(); k < entry.size() - suffix.size(); ++k)
        if (!std::isdigit(static_cast<unsigned char>(entry[k])))
            return false;
    return true;
}

std::string xmlAttribute(const std::string& value) {
    std::string out;
    for (char c : value) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace

std::string pvdFolder(const std::string& path) {
    fs::path p(path);
    return (p.parent_path() / p.stem()).string();
}

void checkPvdFolder(const std::string& folder) {
    std::error_code ec;
    if (!fs::exists(folder, ec))
        return;
    if (!fs::is_directory(folder, ec))
        throw BadInput("'" + folder +
                       "' is a file; the frames of the series go in a folder of "
                       "that name: remove it or choose another name");
    const std::string name = fs::path(folder).filename().string();
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (!it->is_regular_file(ec) || !isFrameOf(name, it->path().filename().string()))
            throw BadInput("the folder '" + folder + "' for the frames holds '" +
                           it->path().filename().string() +
                           "', which is not a frame of an earlier series: remove it or choose "
                           "another name");
    if (ec)
        throw BadInput("cannot list the folder '" + folder + "': " + ec.message());
}

std::string writePvdFrames(const std::string& folder, std::size_t count,
                           const std::function<Frame(std::size_t)>& frame) {
    if (count == 0)
        throw BadInput("not writing '" + folder + "': a series needs at least one frame");
    if (::mkdir(folder.c_str(), 0777) != 0)
        throw IoError("cannot create the folder '" + folder + "': " + std::strerror(errno));
    const std::string name = fs::path(folder).filename().string();
    std::vector<std::string> files;
    std::vector<double> strains;
    for (std::size_t k = 0; k < count; ++k) {
        const Frame f = frame(k);
        files.push_back(frameName(name, k, count));
        strains.push_back(f.strain);
        writeVtp((fs::path(folder) / files.back()).string(), f);
    }
    bool increasing = true;
    for (std::size_t k = 1; k < strains.size(); ++k)
        increasing = increasing && strains[k] > strains[k - 1];
    std::string out = "<?xml version=\"1.0\"?>\n"
                      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                      "<Collection>\n";
    for (std::size_t k = 0; k < count; ++k) {
        out += "<DataSet timestep=\"";
        if (increasing)
            text::appendNumber(out, strains[k]);
        else
            out += std::to_string(k);
        out += "\" group=\"\" part=\"0\" file=\"" + xmlAttribute(name + "/" + files[k]) + "\"/>\n";
    }
    return out + "</Collection>\n</VTKFile>\n";
}

void writePvd(const std::string& path, std::size_t count,
              const std::function<Frame(std::size_t)>& frame) {
    const std::string folder = pvdFolder(path);
    checkPvdFolder(folder);
    OutputBatch batch;
    // The frames first: commit() moves them before the collection that lists them.
    batch.stageFolder(folder);
    batch.stage(path);
    std::string collection;
    batch.write(folder, [&](const std::string& staged) {
        collection = writePvdFrames(staged, count, frame);
    });
    batch.write(path, [&](const std::string& staged) { writeFileAtomically(staged, collection); });
    batch.commit();
}

} // namespace jamscope
