#include "session/RunFrames.hpp"
#include "Error.hpp"
#include "io/PackingFile.hpp"
#include "io/TrajectoryFile.hpp"
#include <cmath>
#include <optional>

namespace jamscope {

long frameIndex(const std::string& path, long k, long count) {
    const long index = k < 0 ? count + k : k;
    if (index < 0 || index >= count)
        throw BadInput("'" + path + "' has " + std::to_string(count) + " frame" +
                       (count == 1 ? "" : "s") + ": the frame must be in [" +
                       std::to_string(-count) + ", " + std::to_string(count - 1) + "], got " +
                       std::to_string(k));
    return index;
}

FrameObservables observablesOf(const Frame& f) {
    return {f.strain, f.energy, f.stress, f.modulus, f.modulusAffine, f.z - f.zIso};
}

MinimizationReport savedStateReport() {
    // A run accepts a state only once it has converged or reached the precision floor; the file
    // does not say which.
    MinimizationReport r;
    r.status = MinimizationStatus::Converged;
    return r;
}

namespace {

template <class Real>
class RunFramesImpl final : public RunFrames {
public:
    RunFramesImpl(std::string path, Trajectory<Real> t, bool trajectory)
        : path_(std::move(path)), run_(std::move(t)), trajectory_(trajectory) {
        spec_.protocol = run_.protocol;
        spec_.ensemble = run_.ensemble;
        spec_.targetPressure = run_.targetPressure;
    }

    bool isTrajectory() const override { return trajectory_; }
    long size() const override { return static_cast<long>(run_.frames.size()); }
    const ProtocolSpec& spec() const override { return spec_; }
    Precision precision() const override { return precisionOf<Real>(); }

    FramePtr frame(long k, bool withMotion) const override {
        const long i = frameIndex(path_, k, size());
        const Packing<Real>& p = run_.frames[i];
        const QuasistaticProtocol<Real> protocol(p, StateRecord<Real>{}, spec_);
        // A packing's observables are measured; a trajectory's are stored, and only what it does
        // not store is found again (the rattlers), unless the motion field asks for the linear
        // response, which gives everything.
        const StateRecord<Real> record = withMotion || !trajectory_
                                             ? protocol.analyze(p, savedStateReport())
                                             : stored(p, run_.observables[i]);
        return std::make_shared<const Frame>(makeFrame(protocol, p, record, i, withMotion));
    }

    std::vector<long> changeFrames() const override {
        std::vector<long> out;
        for (std::size_t k = 1; k < run_.observables.size(); ++k)
            if (run_.observables[k].network != run_.observables[k - 1].network)
                out.push_back(static_cast<long>(k));
        return out;
    }

    std::vector<FrameObservables> observables() const override {
        if (!trajectory_)
            return {observablesOf(*frame(0, false))};
        std::vector<FrameObservables> out;
        for (std::size_t k = 0; k < run_.observables.size(); ++k) {
            const StateRecord<Real>& r = run_.observables[k];
            const int mobile = run_.frames[k].size() - r.rattlers;
            const double zIso = mobile > 0 ? 2.0 * r.contactsIso / mobile : 0.0;
            out.push_back({r.strain, double(r.energy), double(r.stress), double(r.modulus),
                           double(r.modulusAffine), r.z - zIso});
        }
        return out;
    }

    std::vector<Packing<long double>> states() const override {
        std::vector<Packing<long double>> out;
        out.reserve(run_.frames.size());
        for (const Packing<Real>& p : run_.frames)
            out.push_back(convertPacking<long double>(p));
        return out;
    }

private:
    /// The stored observables of a trajectory frame, with the rattlers and the jamming state of
    /// its contact network.
    static StateRecord<Real> stored(const Packing<Real>& p, const StateRecord<Real>& observed) {
        StateRecord<Real> r = observed;
        const ContactNetwork<Real> network(
            p.size(), contactsAmong(p, findPairs(p, Real(0.05) * p.meanDiameter)));
        r.rattler.resize(p.size());
        for (int i = 0; i < p.size(); ++i)
            r.rattler[i] = network.isRattler(i);
        r.jamming = network.jamming();
        // The linear response gives a NaN modulus exactly when the state is not a stable minimum.
        r.stable = std::isfinite(static_cast<double>(observed.modulus));
        return r;
    }

    std::string path_;
    Trajectory<Real> run_;
    bool trajectory_;
    ProtocolSpec spec_;
};

/// The file's precision if it is a trajectory; nullopt if it is not one (a packing, or not HDF5).
std::optional<Precision> trajectoryFilePrecision(const std::string& path) {
    if (packingFormatOf(path) != PackingFormat::H5md)
        return std::nullopt;
    try {
        return trajectoryPrecision(path);
    } catch (const BadInput&) {
        return std::nullopt; // read as a packing, which reports what is wrong with it
    }
}

template <class Real>
std::unique_ptr<RunFrames> openPacking(const std::string& path) {
    Trajectory<Real> t;
    t.frames.push_back(readPacking<Real>(path));
    t.observables.emplace_back();
    return std::make_unique<RunFramesImpl<Real>>(path, std::move(t), false);
}

} // namespace

std::unique_ptr<RunFrames> RunFrames::open(const std::string& path) {
    if (const std::optional<Precision> p = trajectoryFilePrecision(path))
        return withPrecision(*p, [&](auto zero) -> std::unique_ptr<RunFrames> {
            using Real = decltype(zero);
            return std::make_unique<RunFramesImpl<Real>>(path, readTrajectory<Real>(path), true);
        });
    return withPrecision(packingFilePrecision(path),
                         [&](auto zero) { return openPacking<decltype(zero)>(path); });
}

} // namespace jamscope
