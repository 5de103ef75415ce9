// A libFuzzer entry point for one target of FuzzTargets.hpp, chosen at build time
// (JAMSCOPE_FUZZ_TARGET, tests/fuzz/CMakeLists.txt).
#include "FuzzTargets.hpp"
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const jamscope::fuzz::Target* target = [] {
        const auto* t = jamscope::fuzz::findTarget(JAMSCOPE_FUZZ_TARGET);
        if (!t) {
            std::fprintf(stderr, "no fuzz target '%s'\n", JAMSCOPE_FUZZ_TARGET);
            std::abort();
        }
        return t;
    }();
    target->run(data, size);
    return 0;
}
