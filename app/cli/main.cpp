// jamscope-cli: generate, measure, minimize and convert packings from the command line. A thin
// layer over the core engine: it parses options, calls the library and reports.
#include "Arguments.hpp"
#include "Commands.hpp"
#include "Error.hpp"
#include <csignal>
#include <iostream>

namespace {

const char* usage = R"(jamscope-cli: jammed disk packings from the command line

Usage: jamscope-cli COMMAND [OPTIONS]

Commands:
  generate   make a disordered jammed packing or a hexagonal crystal
  measure    print every observable of a packing (--json for one JSON object)
  minimize   minimize the energy of a packing at fixed box
  convert    convert between H5MD (.h5) and extended XYZ (.xyz)
  strain     apply a quasistatic deformation; find and classify every contact change
  landscape  the phi-strain landscape of a packing: families, point and jump lines

Run 'jamscope-cli COMMAND --help' for the options of a command.
Exit codes: 0 ok, 1 system failure, 2 bad usage or input, 3 not converged (output written),
130 interrupted.
)";

std::atomic<bool> interrupted{false};

extern "C" void onInterrupt(int) {
    interrupted.store(true);
}

} // namespace

namespace jamscope::cli {

void Interrupt::install() {
    std::signal(SIGINT, onInterrupt);
}
const std::atomic<bool>* Interrupt::flag() {
    return &interrupted;
}

} // namespace jamscope::cli

int main(int argc, char** argv) {
    using namespace jamscope;
    using namespace jamscope::cli;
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
        std::cerr << "jamscope-cli: unknown command '" << command << "'\n\n" << usage;
        return BadUsage;
    } catch (const UsageError& e) {
        std::cerr << "jamscope-cli " << e.what() << '\n';
        return BadUsage;
    } catch (const BadInput& e) {
        std::cerr << "jamscope-cli " << command << ": " << e.what() << '\n';
        return BadUsage;
    } catch (const Cancelled& e) {
        std::cerr << "jamscope-cli " << command << ": interrupted, nothing written\n";
        return Interrupted;
    } catch (const IoError& e) {
        std::cerr << "jamscope-cli " << command << ": " << e.what() << '\n';
        return Failure;
    } catch (const std::exception& e) {
        std::cerr << "jamscope-cli " << command << ": error: " << e.what() << '\n';
        return Failure;
    }
}
