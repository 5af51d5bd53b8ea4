#pragma once
// Kills a sweep mid-run: starts COMMAND in a shell, waits (up to 60 s) until DIR/points holds a
// finished point file (*.json), sends SIGKILL and returns the number of point files then, for the
// resume tests of both sweep commands.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

namespace bogie::test {

/// Point files (*.json) in DIR/points.
inline int countPointFiles(const std::string& dir) {
    int n = 0;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/points", ec)) {
        if (e.path().extension() == ".json") ++n;
    }
    return n;
}

/// Runs `command` (its output discarded), kills it with SIGKILL once DIR/points has a point
/// file; returns the number of point files after the kill (-1 if the fork failed).
inline int killAfterFirstPoint(const std::string& command, const std::string& dir) {
    const pid_t pid = ::fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        ::execl("/bin/sh", "sh", "-c", ("exec " + command + " >/dev/null 2>&1").c_str(), nullptr);
        ::_exit(127);
    }
    const auto t0 = std::chrono::steady_clock::now();
    while (countPointFiles(dir) < 1 &&
           std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return countPointFiles(dir);
}

}  // namespace bogie::test
