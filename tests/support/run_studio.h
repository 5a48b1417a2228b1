// SPDX-License-Identifier: Apache-2.0
#pragma once

// Runs the real calligraphy-studio binary, as scripts and CI do, and captures what it says.

#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace calligraphy::testing {

struct ProcessResult {
    int status = -1;  ///< exit status, or -1 when it did not exit normally
    std::string out;  ///< stdout
    std::string err;  ///< stderr
};

/// Runs a shell command line (quote arguments yourself) and captures what it says.
inline ProcessResult runCommand(const std::string& commandLine) {
    // Unique per process and call: CTest runs several test executables in one folder at once.
    static int counter = 0;
    const std::string errFile = (std::filesystem::temp_directory_path() /
                                 ("calligraphy-stderr-" + std::to_string(::getpid()) + "-" +
                                  std::to_string(++counter) + ".txt"))
                                    .string();
    const std::string command = commandLine + " 2>" + errFile;
    ProcessResult result;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        return result;
    }
    std::array<char, 4096> buffer{};
    for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) {
        result.out.append(buffer.data(), n);
    }
    const int raw = pclose(pipe);
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    if (FILE* err = fopen(errFile.c_str(), "r")) {
        for (std::size_t n; (n = fread(buffer.data(), 1, buffer.size(), err)) > 0;) {
            result.err.append(buffer.data(), n);
        }
        fclose(err);
        std::remove(errFile.c_str());
    }
    return result;
}

/// Runs `calligraphy-studio <arguments>` through the shell (quote arguments yourself).
inline ProcessResult runStudio(const std::string& arguments) {
    return runCommand(std::string("'") + CALLIGRAPHY_STUDIO + "' " + arguments);
}

}  // namespace calligraphy::testing
