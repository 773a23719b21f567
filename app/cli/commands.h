#pragma once
// The command line of `triact` as a library: a table of subcommands (cli.md), each a
// function, so tests call them as a script would.

#include <iosfwd>
#include <string>
#include <vector>

namespace triact::cli {

// Runs `triact ARGS...` (args[0] is the program name). Output goes to `out`, errors and
// progress to `err`. Returns the exit status: 0 on success, 1 on bad input or usage.
int runCommandLine(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace triact::cli
