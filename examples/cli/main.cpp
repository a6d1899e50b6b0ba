// The `cairn` command-line tool: each component on CSV files, and `cairn demo`, the tour on bundled data.
// Exit codes: 0 success, 2 bad input or usage (one line on stderr), 1 anything else (run.cpp).
#include "run.hpp"

int main(int argc, char** argv) { return cairn::cli::run(argc, argv); }
