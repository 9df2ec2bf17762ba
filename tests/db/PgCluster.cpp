#include "PgCluster.h"
#include "TestDb.h"

#include <arpa/inet.h>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <netinet/in.h>
#include <pwd.h>
#include <sstream>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>
#include <vector>

namespace dbtest {

namespace {

struct State {
    std::mutex m;
    bool tried = false, up = false;
    std::string why, dir, bin, runAs;
    int port = 0;
    int serial = 0;
};
State& state() {
    static State s;
    return s;
}

std::string output(const std::string& cmd) {
    std::string out;
    if (FILE* f = ::popen(cmd.c_str(), "r")) {
        char buf[512];
        while (std::fgets(buf, sizeof buf, f)) out += buf;
        ::pclose(f);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
}

std::string binDir() {
    std::string d = output("pg_config --bindir 2>/dev/null");
    if (!d.empty() && ::access((d + "/initdb").c_str(), X_OK) == 0) return d;
    d = output("ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -n 1");
    if (!d.empty() && ::access((d + "/initdb").c_str(), X_OK) == 0) return d;
    return {};
}

int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    socklen_t n = sizeof a;
    int port = 0;
    if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0)
        port = ntohs(a.sin_port);
    if (fd >= 0) ::close(fd);
    return port;
}

std::string tail(const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    std::string s = ss.str();
    return s.size() > 600 ? s.substr(s.size() - 600) : s;
}

// initdb + pg_ctl start; false with the reason.
bool start(State& s) {
    s.bin = binDir();
    if (s.bin.empty()) return s.why = "no PostgreSQL server binaries (initdb) found", false;
    if (::geteuid() == 0) {  // the server refuses to run as root
        if (!::getpwnam("postgres")) return s.why = "running as root and no postgres user", false;
        s.runAs = "runuser -u postgres -- ";
    }
    // On tmpfs when there is one (TestDb.h): a cluster of throw-away databases needs no disk.
    std::string tmplText = tempDir() + "/flutterlab_pg_XXXXXX";
    std::vector<char> tmpl(tmplText.begin(), tmplText.end());
    tmpl.push_back(0);
    if (!::mkdtemp(tmpl.data())) return s.why = "cannot make a temporary folder", false;
    s.dir = tmpl.data();
    if (::geteuid() == 0 && std::system(("chown postgres: " + s.dir).c_str()) != 0)
        return s.why = "cannot give " + s.dir + " to the postgres user", false;
    const std::string log = s.dir + "/server.log";
    const std::string init = s.runAs + s.bin + "/initdb -D " + s.dir +
                             "/data --auth=trust -U postgres --encoding=UTF8 --locale=C -N > " +
                             s.dir + "/initdb.log 2>&1";
    if (std::system(init.c_str()) != 0)
        return s.why = "initdb failed: " + tail(s.dir + "/initdb.log"), false;
    for (int attempt = 0; attempt < 3 && !s.up; ++attempt) {
        s.port = freePort();
        const std::string opts = "-k " + s.dir + " -p " + std::to_string(s.port) +
                                 " -c listen_addresses=127.0.0.1 -c fsync=off"
                                 " -c synchronous_commit=off -c full_page_writes=off"
                                 " -c max_connections=60";
        const std::string cmd = s.runAs + s.bin + "/pg_ctl -D " + s.dir + "/data -w -t 60 -l " +
                                log + " -o '" + opts + "' start > /dev/null 2>&1";
        s.up = std::system(cmd.c_str()) == 0;
    }
    if (!s.up) return s.why = "pg_ctl start failed: " + tail(log), false;
    return true;
}

void stop(State& s) {
    if (s.up)
        std::system((s.runAs + s.bin + "/pg_ctl -D " + s.dir +
                     "/data -m immediate -w stop > /dev/null 2>&1")
                        .c_str());
    s.up = false;
    if (!s.dir.empty()) std::system(("rm -rf " + s.dir).c_str());
    s.dir.clear();
}

// Stops and removes the cluster when the program ends (a static's destructor, so that the
// benchmark program, which has no GoogleTest, shares this; a forked child that _exit()s
// leaves it to its parent).
struct ClusterStopper {
    ~ClusterStopper() {
        std::lock_guard<std::mutex> lock(state().m);
        stop(state());
    }
};

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

std::string conninfo(const State& s, const std::string& db) {
    return "host=" + s.dir + " port=" + std::to_string(s.port) + " user=postgres dbname=" + db;
}

}  // namespace

bool PgCluster::available(std::string* why) {
    State& s = state();
    static ClusterStopper stopper;  // constructed after the state: destroyed before it
    std::lock_guard<std::mutex> lock(s.m);
    if (!s.tried) {
        s.tried = true;
        if (!start(s)) stop(s);
    }
    if (why) *why = s.why;
    return s.up;
}

bool PgCluster::required() {
    const char* r = std::getenv("FLUTTERLAB_REQUIRE_POSTGRES");
    return r && std::string(r) == "1";
}

std::string PgCluster::adminConninfo() { return conninfo(state(), "postgres"); }
std::string PgCluster::socketDir() { return state().dir; }
int PgCluster::port() { return state().port; }

void PgCluster::exec(const std::string& sql, const std::string& dbConninfo) {
    // Through psql, so that the CLI tests (which do not link flutter_db) share this cluster.
    const std::string cmd = state().bin + "/psql " +
                            quoted(dbConninfo.empty() ? adminConninfo() : dbConninfo) +
                            " -X -q -v ON_ERROR_STOP=1 -c " + quoted(sql) + " > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("psql failed: " + sql);
}

std::string PgCluster::nameOf(const std::string& conninfo) {
    return conninfo.substr(conninfo.rfind("dbname=") + 7);
}

std::string PgCluster::newDatabase(const std::string& tag, const std::string& templateName) {
    int n = 0;
    {
        std::lock_guard<std::mutex> lock(state().m);
        n = ++state().serial;
    }
    std::string safe;
    for (char ch : tag)
        safe += std::isalnum(static_cast<unsigned char>(ch))
                    ? static_cast<char>(std::tolower(static_cast<unsigned char>(ch)))
                    : '_';
    const std::string name =
        "t" + std::to_string(::getpid()) + "_" + std::to_string(n) + "_" + safe;
    // Letters, digits and _ only. FILE_COPY: a copy of the template without WAL-logging it.
    exec("CREATE DATABASE " + name.substr(0, 60) +
         (templateName.empty() ? "" : " TEMPLATE " + templateName) + " STRATEGY FILE_COPY");
    return conninfo(state(), name.substr(0, 60));
}

}  // namespace dbtest
