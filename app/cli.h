#pragma once
// The headless command-line interface: `skinscreen COMMAND [options]`.

#include <QStringList>

namespace skinscreen::app {

/// Runs the CLI on the arguments (argv[0] first). Returns the process exit code:
/// 0 success, 1 a failure the message explains, 2 a usage error.
int runCli(const QStringList& arguments);

} // namespace skinscreen::app
