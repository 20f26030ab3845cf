#pragma once
// Runs the command line in-process and keeps its exit code and output.

#include <sstream>
#include <string>
#include <vector>

#include "app/cli/Cli.h"

namespace kinema::test {

struct CliRun {
    int code;
    std::string out, err;
};

/// `more`: commands from outside kinema_cli (the drawing commands: cli::addRenderCommands).
inline CliRun runKinema(const std::vector<std::string>& args, const std::vector<cli::Registrar>& more = {}) {
    std::ostringstream out, err;
    const int code = kinema::cli::runCli(args, out, err, more);
    return {code, out.str(), err.str()};
}

}  // namespace kinema::test
