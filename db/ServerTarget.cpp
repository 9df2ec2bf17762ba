#include "db/ServerTarget.h"

#include <sys/stat.h>

#include <libpq-fe.h>

#include <cctype>
#include <cstring>

namespace flutter::db {

namespace {
bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

bool isUri(const std::string& t) {
    return startsWith(t, "postgresql://") || startsWith(t, "postgres://");
}

// A URI's query without its password=... parameters.
std::string withoutPasswordParameter(const std::string& query) {
    std::string out;
    size_t start = 0;
    while (start <= query.size()) {
        const size_t amp = query.find('&', start);
        const std::string part = query.substr(start, amp - start);
        if (!part.empty() && !startsWith(part, "password=") && part != "password")
            out += (out.empty() ? "" : "&") + part;
        if (amp == std::string::npos) break;
        start = amp + 1;
    }
    return out;
}

std::string printableUri(const std::string& t) {
    const size_t scheme = t.find("://") + 3;
    const size_t pathAt = t.find_first_of("/?", scheme);
    std::string authority =
        t.substr(scheme, pathAt == std::string::npos ? std::string::npos : pathAt - scheme);
    std::string rest = pathAt == std::string::npos ? "" : t.substr(pathAt);
    const size_t at = authority.rfind('@');
    if (at != std::string::npos) {
        const size_t colon = authority.find(':');
        if (colon < at) authority = authority.substr(0, colon) + authority.substr(at);
    }
    const size_t q = rest.find('?');
    if (q != std::string::npos) {
        const std::string query = withoutPasswordParameter(rest.substr(q + 1));
        rest = rest.substr(0, q) + (query.empty() ? "" : "?" + query);
    }
    return t.substr(0, scheme) + authority + rest;
}

// key=value pairs, values bare or single-quoted with backslash escapes (libpq's grammar).
std::string printableKeyValue(const std::string& t) {
    std::string out;
    size_t i = 0;
    while (i < t.size()) {
        while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
        const size_t keyStart = i;
        while (i < t.size() && t[i] != '=' && !std::isspace(static_cast<unsigned char>(t[i]))) ++i;
        const std::string key = t.substr(keyStart, i - keyStart);
        while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
        if (i < t.size() && t[i] == '=') ++i;
        while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
        const size_t valueStart = i;
        if (i < t.size() && t[i] == '\'') {
            for (++i; i < t.size() && t[i] != '\''; ++i)
                if (t[i] == '\\' && i + 1 < t.size()) ++i;
            if (i < t.size()) ++i;
        } else {
            while (i < t.size() && !std::isspace(static_cast<unsigned char>(t[i]))) ++i;
        }
        if (key.empty() || key == "password") continue;
        out += (out.empty() ? "" : " ") + key + "=" + t.substr(valueStart, i - valueStart);
    }
    return out;
}

const char* const kLibpqKeys[] = {"host",
                                  "hostaddr",
                                  "port",
                                  "dbname",
                                  "user",
                                  "password",
                                  "passfile",
                                  "service",
                                  "connect_timeout",
                                  "options",
                                  "sslmode",
                                  "sslrootcert",
                                  "sslcert",
                                  "sslkey",
                                  "application_name",
                                  "target_session_attrs",
                                  "client_encoding",
                                  "channel_binding",
                                  "gssencmode",
                                  "krbsrvname"};
}  // namespace

bool isServerTarget(const std::string& target) {
    if (isUri(target)) return true;
    size_t i = 0;
    while (i < target.size() && std::isspace(static_cast<unsigned char>(target[i]))) ++i;
    size_t j = i;
    while (j < target.size() &&
           (std::isalnum(static_cast<unsigned char>(target[j])) || target[j] == '_'))
        ++j;
    const std::string key = target.substr(i, j - i);
    while (j < target.size() && target[j] == ' ') ++j;
    if (j >= target.size() || target[j] != '=') return false;
    for (const char* k : kLibpqKeys)
        if (key == k) return true;
    return false;
}

std::string printableTarget(const std::string& target) {
    if (!isServerTarget(target)) return target;
    return isUri(target) ? printableUri(target) : printableKeyValue(target);
}

bool targetHasPassword(const std::string& target) {
    if (!isServerTarget(target)) return false;
    char* err = nullptr;
    PQconninfoOption* opts = PQconninfoParse(target.c_str(), &err);
    if (!opts) {
        PQfreemem(err);
        // Unparsable: the printable form differs from the original only where a password was.
        return printableTarget(target) != target;
    }
    bool has = false;
    for (auto* o = opts; o->keyword; ++o)
        if (std::strcmp(o->keyword, "password") == 0 && o->val && *o->val) has = true;
    PQconninfoFree(opts);
    return has;
}

bool isOpenableTarget(const std::string& target) {
    struct stat st {};
    return isServerTarget(target) || (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode));
}

}  // namespace flutter::db
