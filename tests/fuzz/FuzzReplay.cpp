// Replays the committed corpus of a fuzz target (FuzzTargets.hpp) under the normal compilers and
// the sanitizers, as a ctest test:
//
//   fuzz_replay TARGET FOLDER     every file of FOLDER, and deterministic variants of each: 16
//                                 truncations (lengths k/16 of the file) and 16 single-bit flips
//                                 (from a fixed-seed generator), all in this process;
//   fuzz_replay --cli CLI TARGET FOLDER
//                                 every file through the command-line tool (`measure FILE`): it
//                                 must exit 0, or 2 with a message and nothing of HDF5's own
//                                 diagnostics (HDF5 printed "infinite loop closing library" at
//                                 exit).
//
// A failing input aborts the run; its name and variant are printed first.
#include "FuzzTargets.hpp"
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using jamscope::fuzz::Target;

char current[512] = "";

void reportCurrent(int sig) {
    const char head[] = "fuzz_replay: failed on ";
    (void)!write(2, head, sizeof head - 1);
    (void)!write(2, current, std::strlen(current));
    (void)!write(2, "\n", 1);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void setCurrent(const std::string& what) {
    std::snprintf(current, sizeof current, "%s", what.c_str());
}

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<fs::path> corpus(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder))
        if (e.is_regular_file())
            files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

void run(const Target& t, const std::string& bytes) {
    t.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

int replay(const Target& t, const fs::path& folder) {
    std::signal(SIGABRT, reportCurrent);
    std::signal(SIGSEGV, reportCurrent);
    long inputs = 0, runs = 0;
    std::mt19937_64 rng(11);
    for (const fs::path& file : corpus(folder)) {
        const std::string bytes = readAll(file);
        ++inputs;
        setCurrent(file.string());
        run(t, bytes);
        ++runs;
        for (std::size_t k = 0; k < 16 && !bytes.empty(); ++k) {
            const std::size_t length = bytes.size() * k / 16;
            setCurrent(file.string() + " truncated to " + std::to_string(length) + " bytes");
            run(t, bytes.substr(0, length));
            std::string flipped = bytes;
            const std::size_t at = rng() % bytes.size();
            const int bit = static_cast<int>(rng() % 8);
            flipped[at] = static_cast<char>(flipped[at] ^ (1 << bit));
            setCurrent(file.string() + " with bit " + std::to_string(bit) + " of byte " +
                       std::to_string(at) + " flipped");
            run(t, flipped);
            runs += 2;
        }
    }
    if (inputs == 0) {
        std::fprintf(stderr, "fuzz_replay: no corpus files in %s\n", folder.c_str());
        return 1;
    }
    std::printf("%s: %ld corpus inputs, %ld runs, every one accepted or refused as bad input\n",
                t.name, inputs, runs);
    return 0;
}

struct Outcome {
    int status = 0;
    std::string err;
};

Outcome runCli(const std::vector<std::string>& argv) {
    int pipeFd[2];
    if (pipe(pipeFd) != 0)
        return {-1, "pipe failed"};
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(pipeFd[1], 2);
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, 1);
        close(pipeFd[0]);
        std::vector<char*> args;
        for (const auto& a : argv)
            args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        _exit(127);
    }
    close(pipeFd[1]);
    Outcome o;
    char buf[4096];
    for (ssize_t n; (n = read(pipeFd[0], buf, sizeof buf)) > 0;)
        o.err.append(buf, static_cast<std::size_t>(n));
    close(pipeFd[0]);
    waitpid(pid, &o.status, 0);
    return o;
}

/// stderr without the AddressSanitizer's notes that an absurd allocation returned null
/// ("==PID==WARNING: AddressSanitizer failed to allocate ..."): HDF5 asks for such sizes on some
/// corrupt files and handles the failure; the note is the sanitizer's (allocator_may_return_null),
/// not the program's output.
std::string withoutAllocationNotes(const std::string& err) {
    std::string out;
    std::size_t at = 0;
    while (at < err.size()) {
        const std::size_t end = std::min(err.find('\n', at), err.size());
        const std::string line = err.substr(at, end - at);
        if (!(line.rfind("==", 0) == 0 &&
              line.find("WARNING: AddressSanitizer failed to allocate") != std::string::npos))
            out += line + (end < err.size() ? "\n" : "");
        at = end + 1;
    }
    return out;
}

int replayCli(const std::string& cli, const Target& t, const fs::path& folder) {
    const fs::path dir =
        fs::temp_directory_path() / ("jamscope-fuzz-cli-" + std::to_string(getpid()));
    fs::create_directories(dir);
    const fs::path input = dir / (std::string("input") + t.extension);
    long refused = 0, accepted = 0;
    int failures = 0;
    for (const fs::path& file : corpus(folder)) {
        fs::copy_file(file, input, fs::copy_options::overwrite_existing);
        std::vector<std::string> argv = {cli, "measure", input.string()};
        if (std::string(t.name) == "trajectory")
            argv.insert(argv.end(), {"--frame", "0"});
        Outcome o = runCli(argv);
        o.err = withoutAllocationNotes(o.err);
        const int code = WIFEXITED(o.status) ? WEXITSTATUS(o.status) : -WTERMSIG(o.status);
        const bool hdf5Noise = o.err.find("HDF5-DIAG") != std::string::npos ||
                               o.err.find("infinite loop") != std::string::npos;
        const bool ok =
            (code == 0 && o.err.empty()) || (code == 2 && !o.err.empty() && !hdf5Noise &&
                                             std::count(o.err.begin(), o.err.end(), '\n') == 1);
        (code == 0 ? accepted : refused) += 1;
        if (!ok) {
            ++failures;
            std::fprintf(stderr, "fuzz_replay --cli: %s: exit %d, stderr:\n%s\n", file.c_str(),
                         code, o.err.c_str());
        }
    }
    fs::remove_all(dir);
    std::printf("%s through %s measure: %ld accepted, %ld refused with exit 2 and one line, %d "
                "wrong\n",
                t.name, cli.c_str(), accepted, refused, failures);
    return failures == 0 && accepted + refused > 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    const bool cli = argc == 5 && std::string(argv[1]) == "--cli";
    if (argc != 3 && !cli) {
        std::fprintf(stderr, "usage: fuzz_replay TARGET FOLDER | fuzz_replay --cli CLI TARGET "
                             "FOLDER\n");
        return 1;
    }
    const Target* t = jamscope::fuzz::findTarget(argv[cli ? 3 : 1]);
    if (!t) {
        std::fprintf(stderr, "fuzz_replay: no target '%s'\n", argv[cli ? 3 : 1]);
        return 1;
    }
    return cli ? replayCli(argv[2], *t, argv[4]) : replay(*t, argv[2]);
}
