#include "io/ExtendedXyzTrajectory.hpp"
#include "Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/ExtendedXyzFile.hpp"
#include "io/ObservableFields.hpp"
#include "io/TextFile.hpp"

namespace jamscope {

template <class Real>
std::string extendedXyzTrajectoryText(const Trajectory<Real>& t) {
    if (t.frames.empty() || t.frames.size() != t.observables.size())
        throw BadInput("a trajectory with " + std::to_string(t.frames.size()) + " frames and " +
                       std::to_string(t.observables.size()) +
                       " records cannot be written as extended XYZ (one record per frame)");
    std::string out;
    for (std::size_t k = 0; k < t.frames.size(); ++k) {
        std::string keys = "frame=" + std::to_string(k) + " protocol=" + toString(t.protocol) +
                           " ensemble=" + toString(t.ensemble) + " target_pressure=";
        text::appendNumber(keys, t.targetPressure);
        const auto fields = observableFields(t.protocol, t.ensemble, t.observables[k]);
        // The first field is the strain, under its own name: gamma and eta are keys of every
        // frame already (exact), so it goes under "strain" to keep every key unique.
        keys += " strain_name=" + fields.front().first + " strain=" + fields.front().second;
        for (std::size_t f = 1; f < fields.size(); ++f)
            keys += " " + fields[f].first + "=" + fields[f].second;
        out += extendedXyzFrameText(t.frames[k], keys);
    }
    return out;
}

template <class Real>
void writeExtendedXyzTrajectory(const std::string& path, const Trajectory<Real>& t) {
    std::string contents;
    try {
        contents = extendedXyzTrajectoryText(t);
    } catch (const BadInput& e) {
        throw BadInput("not writing '" + path + "': " + e.what());
    }
    writeFileAtomically(path, contents);
}

template std::string extendedXyzTrajectoryText(const Trajectory<double>&);
template std::string extendedXyzTrajectoryText(const Trajectory<long double>&);
template void writeExtendedXyzTrajectory(const std::string&, const Trajectory<double>&);
template void writeExtendedXyzTrajectory(const std::string&, const Trajectory<long double>&);

} // namespace jamscope
