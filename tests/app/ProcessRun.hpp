#pragma once
// Runs a program of the project (jamscope-cli, jamscope) to completion for the end-to-end tests.
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtGlobal>
#include <functional>

struct ProcessRun {
    int code = -1; ///< exit code, -1 if the program crashed
    QString out, err;
};

/// setup, if given, prepares the process before it starts (its environment, a child modifier).
inline ProcessRun runProgram(const QString& program, const QStringList& args,
                             const std::function<void(QProcess&)>& setup = {}) {
    QProcess p;
    if (setup)
        setup(p);
    p.start(program, args);
    if (!p.waitForFinished(300000))
        qFatal("%s did not finish", qPrintable(program));
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}
