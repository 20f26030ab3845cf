// Runs a libFuzzer target over files without libFuzzer: `<runner> FILE_OR_FOLDER...` calls
// LLVMFuzzerTestOneInput once per file (every file of a folder, sorted), so that the normal build checks
// each fuzz target's seed corpus (tests/fuzz/corpus/<target>/) as a CTest test. A target that aborts fails
// the test; an exception escaping the target is reported with the file's name.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    std::vector<std::filesystem::path> files;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path arg = argv[i];
        if (std::filesystem::is_directory(arg)) {
            for (const auto& entry : std::filesystem::directory_iterator(arg))
                if (entry.is_regular_file()) files.push_back(entry.path());
        } else {
            files.push_back(arg);
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) {
        std::cerr << "no seed files given\n";
        return 1;
    }
    for (const auto& file : files) {
        std::ifstream in(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        try {
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            std::cerr << file.string() << ": an exception left the target: " << e.what() << "\n";
            return 1;
        }
    }
    std::cout << files.size() << " seed files passed\n";
    return 0;
}
