#pragma once
// What a frame carries beyond the state itself (positions, diameters, contacts and their forces,
// the scalar observables, the events): what the scene shows. The app passes the scene's choice to
// the engine with its settings; a frame leaves out what is not shown, and when a hidden part is
// shown again the current frame is built again with it (Session::configure).
//
// Only what is computed or copied for display alone is optional. The motion field dr/dq and the
// moduli come out of the one linear-response solve of every state, which the stepper needs anyway
// (its next prediction, the event locator and the classifier use the motion field; the events
// carry the change of the modulus), so the record always has them and a frame only copies them.

namespace jamscope {

struct FrameContent {
    bool motion = true;       ///< the motion field dr/dq, 2N numbers (the view's arrows)
    bool diskPressure = true; ///< the per-disk pressure, N numbers (disks coloured by it)

    /// Whether a frame made with this content has everything `wanted` asks for.
    bool covers(const FrameContent& wanted) const {
        return (motion || !wanted.motion) && (diskPressure || !wanted.diskPressure);
    }
    bool operator==(const FrameContent& o) const {
        return motion == o.motion && diskPressure == o.diskPressure;
    }
    bool operator!=(const FrameContent& o) const { return !(*this == o); }
};

} // namespace jamscope
