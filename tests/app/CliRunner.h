#pragma once
// Runs the real flutterlab executable in a child process and captures its output; the
// helpers the CLI tests share (temporary database files, the JSON a command printed).
#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace clitest {

struct CliResult {
    int code = -1;
    std::string out, err;
};

inline std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) {
        if (c == '\'')
            q += "'\\''";
        else
            q += c;
    }
    return q + "'";
}

inline std::string slurp(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

inline CliResult runCli(const std::vector<std::string>& args, const std::string& env = "") {
    static int counter = 0;
    const std::string base =
        "/tmp/flutterlab_cli_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    // Every run gets the test tree's own demo database (never the user's), unless env says
    // otherwise.
    std::string cmd = "FLUTTERLAB_DEMO_DB=" + shellQuote(FLUTTERLAB_TEST_DEMO_DB) + " ";
    if (!env.empty()) cmd += env + " ";
    cmd += shellQuote(FLUTTERLAB_BINARY);
    for (const auto& a : args) cmd += " " + shellQuote(a);
    cmd += " >" + base + ".out 2>" + base + ".err </dev/null";
    int st = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.out = slurp(base + ".out");
    r.err = slurp(base + ".err");
    std::remove((base + ".out").c_str());
    std::remove((base + ".err").c_str());
    return r;
}

// A temporary database file /tmp/flutterlab_cli_<pid>_<tag>.flab, removed (with its -wal and
// -shm) before and after.
struct TempDb {
    std::string path;
    explicit TempDb(const std::string& tag)
        : path("/tmp/flutterlab_cli_" + std::to_string(getpid()) + "_" + tag + ".flab") {
        clean();
    }
    ~TempDb() { clean(); }
    TempDb(const TempDb&) = delete;
    TempDb& operator=(const TempDb&) = delete;
    void clean() const {
        for (const char* e : {"", "-wal", "-shm"}) std::remove((path + e).c_str());
    }
};

// The JSON object printed on stdout (an empty object when it is not one).
inline QJsonObject jsonObject(const std::string& out) {
    return QJsonDocument::fromJson(QByteArray::fromStdString(out)).object();
}
// The same of a run, failing the test (with its output) when stdout is not a JSON object.
inline QJsonObject jsonObject(const CliResult& r) {
    const auto doc = QJsonDocument::fromJson(QByteArray::fromStdString(r.out));
    EXPECT_TRUE(doc.isObject()) << r.out << r.err;
    return doc.object();
}

}  // namespace clitest
