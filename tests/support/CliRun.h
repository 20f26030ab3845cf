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

inline CliRun runKinema(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int code = kinema::cli::runCli(args, out, err);
    return {code, out.str(), err.str()};
}

}  // namespace kinema::test
