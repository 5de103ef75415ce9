#include "MoviePlan.hpp"
#include <algorithm>
#include <cmath>

namespace jamscope {

MoviePlan planMovie(long states, const std::vector<long>& changes, double holdSeconds, double fps) {
    MoviePlan plan;
    plan.holdFrames = holdSeconds > 0 && fps > 0 ? std::lround(holdSeconds * fps) : 0;
    std::vector<long> sorted = changes;
    std::sort(sorted.begin(), sorted.end());
    for (long k = 0; k < states; ++k) {
        const bool change = std::binary_search(sorted.begin(), sorted.end(), k);
        plan.frames.push_back({k, change, false});
        if (change)
            for (long h = 0; h < plan.holdFrames; ++h)
                plan.frames.push_back({k, true, true});
    }
    return plan;
}

} // namespace jamscope
