#pragma once
// The process's peak resident memory, for the memory bounds of the benchmarks and tests (Linux:
// /proc/self/status's VmHWM, started again from what is resident now by clear_refs 5, Linux 4.0 on).

#include <QByteArray>
#include <QFile>
#include <QString>

namespace skinscreen::testing {

// The peak resident memory (VmHWM) in MB since the process started or resetPeakMemory(); -1 if unknown.
inline double peakMemoryMb() {
    QFile f(QStringLiteral("/proc/self/status"));
    if (!f.open(QIODevice::ReadOnly)) return -1;
    for (const QByteArray& line : f.readAll().split('\n'))
        if (line.startsWith("VmHWM:")) return line.mid(6).trimmed().split(' ').front().toDouble() / 1024.0;
    return -1;
}

// Starts the peak again from what is resident now; false if the kernel would not.
inline bool resetPeakMemory() {
    QFile f(QStringLiteral("/proc/self/clear_refs"));
    return f.open(QIODevice::WriteOnly) && f.write("5") == 1;
}

} // namespace skinscreen::testing
