#pragma once
// Helpers of the libFuzzer targets: each input is written to a per-process temporary file (in
// /dev/shm when it exists) and handed to the parser under test through its normal file API, so the
// code fuzzed is exactly the code users run. Expected rejections (bogie::InputError and friends)
// are not findings; crashes, sanitizer reports, hangs and other exceptions are.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include "bogie/common/errors.h"

namespace fuzz {

inline std::string tempPath(const std::string& suffix) {
    const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return std::string(dir) + "/bogie-fuzz-" + std::to_string(::getpid()) + suffix;
}

inline std::string writeInput(const uint8_t* data, size_t size, const std::string& suffix) {
    const std::string path = tempPath(suffix);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                                static_cast<std::streamsize>(size));
    return path;
}

template <typename F>
void expectOnlyInputErrors(F&& f) {
    try {
        f();
    } catch (const bogie::InputError&) {
    } catch (const bogie::DerailmentError&) {
    } catch (const bogie::SolverError&) {
    }
}

}  // namespace fuzz
