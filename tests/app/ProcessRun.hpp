#pragma once
// Runs a program of the project (jamscope-cli, jamscope) to completion for the end-to-end tests.
#include <QProcess>
#include <QString>
#include <QStringList>
#include <QtGlobal>

struct ProcessRun {
    int code = -1; ///< exit code, -1 if the program crashed
    QString out, err;
};

inline ProcessRun runProgram(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(300000))
        qFatal("%s did not finish", qPrintable(program));
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}
