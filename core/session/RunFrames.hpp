#pragma once
// The frames of a saved run, for drawing it (`jamscope-cli render` and `movie`, the app's movie of
// a trajectory): a packing file (one state) or an H5MD trajectory (its states in order), each
// state turned into a Frame by the engine when it is asked for: its contacts and forces, the
// rattlers, and, when asked, the motion field dr/dq by linear response (paper Sec. II; the same
// QuasistaticProtocol::analyze as a run). A trajectory's observables are those it stores; a
// packing's are measured. A packing is taken as under simple shear at fixed phi (its dr/dq is
// dr/dgamma), a trajectory under its own protocol.
//
// The contact changes: a trajectory stores the contact network's identity at every frame, so the
// frames whose network differs from the one before are exactly the frames reached by a step in
// which the contacts changed (the strain command locates every change within the step it happens
// in, and a step whose ends have the same network has none it reports).
#include "Real.hpp"
#include "session/Frame.hpp"
#include <memory>
#include <string>
#include <vector>

namespace jamscope {

/// What the plots of a run show at one frame (the energy is U, or H at fixed pressure).
struct FrameObservables {
    double strain = 0, energy = 0, stress = 0, modulus = 0, modulusAffine = 0, excessZ = 0;
};
FrameObservables observablesOf(const Frame& frame);

class RunFrames {
public:
    /// Opens a packing (.h5 and its aliases, .xyz, .extxyz) or a trajectory (.h5), in the file's
    /// own precision. Throws BadInput naming the file and what is wrong.
    static std::unique_ptr<RunFrames> open(const std::string& path);
    virtual ~RunFrames() = default;

    virtual bool isTrajectory() const = 0;
    virtual long size() const = 0;
    virtual const ProtocolSpec& spec() const = 0;
    virtual Precision precision() const = 0;
    /// Frame k, 0 <= k < size() (BadInput naming the valid range otherwise); with the motion
    /// field if withMotion.
    virtual FramePtr frame(long k, bool withMotion) const = 0;
    /// The frames reached by a step in which the contact network changed, increasing.
    virtual std::vector<long> changeFrames() const = 0;
    /// The observables of every frame (stored in a trajectory; measured for a packing).
    virtual std::vector<FrameObservables> observables() const = 0;
    /// Every state, widened to extended precision (exactly), for a session to continue from.
    virtual std::vector<Packing<long double>> states() const = 0;
};

/// How a saved state was minimized, as far as a file tells: converged (a run accepts a state only
/// once it has converged or reached the precision floor; the file does not say which).
MinimizationReport savedStateReport();

/// The frame index k of a run of `count` frames given as K (negative counts from the end: -1 is
/// the last). BadInput naming the valid range.
long frameIndex(const std::string& path, long k, long count);

} // namespace jamscope
