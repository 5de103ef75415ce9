#pragma once
// Which state each frame of a movie shows: every state of the run once, in order, and each state
// reached by a contact change held for a while longer, so that a class can see the change (the
// contacts added and removed, and the state before it dashed, stay on screen).
#include <vector>

namespace jamscope {

struct MovieFrame {
    long state = 0;      ///< the run's frame shown
    bool change = false; ///< a contact change happened in the step that reached it
    bool held = false;   ///< a repetition held after it
};

struct MoviePlan {
    std::vector<MovieFrame> frames;
    long holdFrames = 0; ///< extra frames per change
};

/// The plan for `states` states, with these change states (any order), each held
/// round(holdSeconds * fps) extra frames: states + changes x that many frames in all.
MoviePlan planMovie(long states, const std::vector<long>& changes, double holdSeconds, double fps);

} // namespace jamscope
