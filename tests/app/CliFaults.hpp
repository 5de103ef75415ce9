#pragma once
// Faults for the end-to-end tests of jamscope-cli (issue 11, standing checks): a full disk, a
// read-only folder (also when the tests run as root), a terminal for stderr, and the hidden
// temporaries a write may leave.
#include "../core/DeadProcess.hpp"
#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <cerrno>
#include <functional>
#include <grp.h>
#include <pty.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace faults {

/// The child may write at most `bytes` to any file (RLIMIT_FSIZE): the write that would pass the
/// limit fails as on a full disk. Deterministic, and allowed to any user (a small tmpfs needs the
/// right to mount).
inline std::function<void(QProcess&)> fileSizeLimit(rlim_t bytes) {
    return [bytes](QProcess& p) {
        p.setChildProcessModifier([bytes] {
            const rlimit limit{bytes, bytes};
            if (::setrlimit(RLIMIT_FSIZE, &limit) != 0)
                ::_exit(127);
        });
    };
}

/// The child runs as the unprivileged user nobody when the tests run as root, so that a folder
/// without write permission is one for it (root writes anywhere).
inline std::function<void(QProcess&)> unprivileged() {
    return [](QProcess& p) {
        p.setChildProcessModifier([] {
            if (::geteuid() == 0 &&
                (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0))
                ::_exit(127);
        });
    };
}

/// The hidden temporaries and staging folders (".NAME.tmp-...") in folder.
inline QStringList temporaries(const QString& folder) {
    return QDir(folder).entryList({".*.tmp-*"}, QDir::Files | QDir::Dirs | QDir::Hidden |
                                                    QDir::System | QDir::NoDotAndDotDot);
}

inline QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

struct TerminalRun {
    int code = -1;
    QByteArray output; ///< stdout and stderr, both on the terminal
};

/// Runs program with a pseudo-terminal as its stdout and stderr, as a user at a terminal would.
inline TerminalRun runOnTerminal(const QString& program, const QStringList& args) {
    std::vector<std::string> words{program.toStdString()};
    for (const QString& a : args)
        words.push_back(a.toStdString());
    std::vector<char*> argv;
    for (std::string& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    int terminal = -1;
    const pid_t pid = ::forkpty(&terminal, nullptr, nullptr, nullptr);
    if (pid == 0) {
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    TerminalRun run;
    if (pid < 0)
        return run;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(terminal, buffer, sizeof buffer);
        if (n > 0)
            run.output.append(buffer, static_cast<int>(n));
        else if (n < 0 && errno == EINTR)
            continue;
        else
            break; // EIO once the child has closed the terminal
    }
    ::close(terminal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

} // namespace faults
