#include "io/LandscapeFile.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/LandscapeFileCells.hpp"
#include "io/LandscapeFileChanges.hpp"
#include "io/LandscapeFileFamilies.hpp"
#include "io/LandscapeFileGrid.hpp"
#include "io/LandscapeFileLines.hpp"

// The sections of the file are written and read in io/LandscapeFile*.cpp, one concept each: the
// grid (parameters, source, columns), the cells (and networks), the located changes (events and
// seams), the families, and the lines (boundaries, lines and merges).

namespace jamscope {

namespace {

using namespace landscapefile;

template <class Real>
std::string fileImage(const std::string& label, const Landscape<Real>& ls,
                      const LandscapeAnalysis& a) {
    const std::size_t cells = std::size_t(a.columns) * a.rows;
    const std::size_t estimate =
        cells * (2 * ls.source.size() + 24) * sizeof(Real) + (std::size_t(1) << 20);
    hdf5::File f = h5md::createInMemory(label, estimate);
    h5md::writeHeader(f);
    writeSource(f, ls.source);
    writeParameters(f, ls);
    const Group root = hdf5::createGroup(f, kRoot);
    writeColumns(root, ls);
    writeCells(root, ls, a);
    writeNetworks(root, a);
    writeEvents(root, ls, a);
    writeSeams(root, ls);
    writeFamilies(root, a);
    writeBoundaries(root, a);
    writeLines(root, a);
    writeMerges(root, a);
    return h5md::takeImage(f);
}

void checkLandscape(const Source& s) {
    h5md::checkHeader(s, kKind);
    h5md::requireGroup(s, kRoot, kKind);
}

template <class Real>
LandscapeFileContents<Real> readContents(const Source& s) {
    LandscapeFileContents<Real> out;
    Landscape<Real>& ls = out.landscape;
    LandscapeAnalysis& a = out.analysis;
    ls.spec = readSpec(s);
    ls.source = readSource<Real>(s);
    a.columns = ls.spec.strainAxis.count;
    a.rows = ls.spec.phiAxis.count;
    readColumns(s, ls);
    readNetworks(s, a, ls.source.size());
    readCells(s, ls, a);
    readEvents(s, ls, a);
    readSeams(s, ls);
    readFamilies(s, a);
    readBoundaries(s, a);
    readLines(s, a);
    readMerges(s, a);
    return out;
}

} // namespace

template <class Real>
void writeLandscape(const std::string& path, const Landscape<Real>& landscape,
                    const LandscapeAnalysis& analysis) {
    std::string image;
    {
        const hdf5::QuietErrors quiet;
        try {
            image = fileImage("in-memory image of " + path, landscape, analysis);
        } catch (const hdf5::Error& e) {
            throw IoError("cannot write '" + path + "': " + e.what());
        }
    }
    writeFileAtomically(path, image);
}

Precision landscapePrecision(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkLandscape(s);
        return h5md::readPrecision(s, kKind);
    });
}

template <class Real>
LandscapeFileContents<Real> readLandscape(const std::string& path) {
    return h5md::reading(path, [](const Source& s) {
        checkLandscape(s);
        const Precision stored = h5md::readPrecision(s, kKind);
        if (stored != precisionOf<Real>())
            bad(s.path, "the landscape is stored in " + toString(stored) +
                            " precision; read it in that precision");
        return readContents<Real>(s);
    });
}

template void writeLandscape(const std::string&, const Landscape<double>&,
                             const LandscapeAnalysis&);
template void writeLandscape(const std::string&, const Landscape<long double>&,
                             const LandscapeAnalysis&);
template LandscapeFileContents<double> readLandscape(const std::string&);
template LandscapeFileContents<long double> readLandscape(const std::string&);

} // namespace jamscope
