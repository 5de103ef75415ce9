// jamscope-cli: generate, measure, minimize and convert packings from the command line. A thin
// layer over the core engine: it parses options, calls the library and reports.
#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include <csignal>
#include <iostream>
#include <signal.h>

namespace {

const char* usage = R"(jamscope-cli: jammed disk packings from the command line

Usage: jamscope-cli COMMAND [OPTIONS]

Commands:
  generate   make a disordered jammed packing or a hexagonal crystal
  measure    print every observable of a packing (--json for one JSON object)
  minimize   minimize the energy of a packing at fixed box
  convert    convert between file formats by extension: H5MD, extended XYZ, LAMMPS, VTK, CSV
  strain     apply a quasistatic deformation; find and classify every contact change
  landscape  the phi-strain landscape of a packing: families, point and jump lines
  render     draw a packing or a trajectory frame as PNG (any size), SVG or PDF
  movie      a trajectory as an MP4 or GIF movie (through ffmpeg) or a PNG sequence

Run 'jamscope-cli COMMAND --help' for the options of a command.
Every output is checked before the work (a file name, not a folder; a folder that takes it; not
the input nor another output) and written all or nothing.
Exit codes: 0 ok, 1 system failure (nothing written), 2 bad usage or input (nothing written),
3 not converged (output written), 130 interrupted by Ctrl-C (SIGINT) or SIGTERM ('strain' writes
the steps computed so far, the other commands nothing).
)";

std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");

extern "C" void onInterrupt(int) {
    interrupted.store(true);
}

/// The message without a leading "COMMAND: " that the caller's prefix already gives.
std::string withoutPrefix(const std::string& command, const std::string& message) {
    const std::string prefix = command + ": ";
    return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

} // namespace

namespace jamscope::cli {

void Interrupt::install() {
    // SIGTERM (kill, a batch system's time limit) is a request to stop like Ctrl-C: the run ends
    // at the next step and writes what it has. The handler stays installed, so a second signal
    // does not kill the process half-way through its writes (SIGKILL still does; the next write
    // of the same file removes what that leaves, io/AtomicFile.hpp).
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}
const std::atomic<bool>* Interrupt::flag() {
    return &interrupted;
}

} // namespace jamscope::cli

int main(int argc, char** argv) {
    using namespace jamscope;
    using namespace jamscope::cli;
    // Over a file-size limit (ulimit -f) a write fails with EFBIG, reported like a full disk,
    // instead of the default SIGXFSZ killing the process in the middle of it.
    std::signal(SIGXFSZ, SIG_IGN);
    if (argc < 2) {
        std::cerr << usage;
        return BadUsage;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        if (command == "--help" || command == "-h" || command == "help") {
            std::cout << usage;
            return Ok;
        }
        if (command == "generate")
            return generateCommand(args);
        if (command == "measure")
            return measureCommand(args);
        if (command == "minimize")
            return minimizeCommand(args);
        if (command == "convert")
            return convertCommand(args);
        if (command == "strain")
            return strainCommand(args);
        if (command == "landscape")
            return landscapeCommand(args);
        if (command == "render")
            return renderCommand(args);
        if (command == "movie")
            return movieCommand(args);
        std::cerr << "jamscope-cli: unknown command '" << command << "'\n\n" << usage;
        return BadUsage;
    } catch (const UsageError& e) {
        std::cerr << "jamscope-cli " << e.what() << '\n';
        return BadUsage;
    } catch (const BadInput& e) {
        std::cerr << "jamscope-cli " << command << ": " << withoutPrefix(command, e.what())
                  << "; nothing written\n";
        return BadUsage;
    } catch (const Cancelled&) {
        std::cerr << "jamscope-cli " << command << ": interrupted, nothing written\n";
        return Interrupted;
    } catch (const IoError& e) {
        std::cerr << "jamscope-cli " << command << ": " << withoutPrefix(command, e.what())
                  << "; nothing written\n";
        return Failure;
    } catch (const std::exception& e) {
        std::cerr << "jamscope-cli " << command << ": error: " << withoutPrefix(command, e.what())
                  << "; nothing written\n";
        return Failure;
    }
}
