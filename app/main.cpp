// Kinema's entry point: a command (`kinema info FILE`, ...) runs the command line; anything else
// opens the desktop program (when built) on the given file or on the built-in demo.

#include <iostream>
#include <string>
#include <vector>

#include "app/cli/Cli.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return kinema::cli::runCli(args, std::cout, std::cerr);
}
