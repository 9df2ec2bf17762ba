#pragma once
// A temporary database file for one test, removed (with -wal/-shm) afterwards.
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace dbtest {

// On tmpfs (/dev/shm) when there is one: fsync is then free, which keeps the tests fast on a
// busy disk. Crash safety against SIGKILL does not depend on fsync (the kernel keeps the
// written pages); power-loss durability is not what these tests check.
inline std::string tempDir() {
    static const std::string d = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    return d;
}

inline std::string tempPath(const std::string& tag) {
    static int n = 0;
    return tempDir() + "/flutterlab_dbtest_" + std::to_string(::getpid()) + "_" +
           std::to_string(n++) + "_" + tag + ".flab";
}

struct TempFile {
    std::string path;
    explicit TempFile(const std::string& tag) : path(tempPath(tag)) { remove(); }
    ~TempFile() { remove(); }
    void remove() const {
        for (const char* ext : {"", "-wal", "-shm", "-journal"}) std::remove((path + ext).c_str());
    }
};

inline std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}
// The message of what f throws; empty when it throws nothing.
inline std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

inline void spit(const std::string& path, const std::string& bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << bytes;
}

}  // namespace dbtest

#include <sys/wait.h>
namespace dbtest {
// The pid of a process that has exited and been reaped (so no process of this pid is alive,
// barring reuse of the number in the instant between).
inline int deadPid() {
    const pid_t p = ::fork();
    if (p == 0) ::_exit(0);
    int status = 0;
    ::waitpid(p, &status, 0);
    return static_cast<int>(p);
}
}  // namespace dbtest
