#pragma once
// The fuzz targets (issue 11, standing checks): one function per reader of outside input, run on
// arbitrary bytes. Each target returns normally when the reader accepts the bytes or refuses them
// with BadInput (a command-line number with UsageError), and aborts on anything else, so that
// libFuzzer and the replay driver see every other outcome (another exception, a non-finite energy
// of an accepted packing) as a failure; crashes, hangs and huge allocations are theirs to catch.
//
// Run two ways: fuzz_replay over the committed corpus (tests/fuzz/corpus, in every build and
// under the sanitizers), and the libFuzzer executables fuzz_NAME built with -DJAMSCOPE_FUZZ=ON and
// clang (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace jamscope::fuzz {

struct Target {
    const char* name;      ///< also the corpus folder, tests/fuzz/corpus/NAME
    const char* extension; ///< of the file the bytes are written to ("" for in-memory targets)
    void (*run)(const std::uint8_t* data, std::size_t size);
};

const std::vector<Target>& targets();
/// The target called name, or nullptr.
const Target* findTarget(const std::string& name);

} // namespace jamscope::fuzz
