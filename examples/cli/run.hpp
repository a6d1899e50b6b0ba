// The whole `cairn` tool as a function, for main and for tests that drive the tool in-process (the fuzz targets).
#pragma once

namespace cairn::cli {

/// Parses argv (argv[0] is the program name), runs the subcommand and returns the exit code: 0 success, 2 bad input
/// or usage (one line on stderr), 1 anything else (an output that could not be written, an internal error).
int run(int argc, char** argv);

}  // namespace cairn::cli
