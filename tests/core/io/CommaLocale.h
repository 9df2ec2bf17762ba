#pragma once
// For the tests that prove numbers do not depend on the process locale: a comma-decimal C
// locale for the scope of a test (when the machine has one: scripts/install-deps generates
// de_DE.UTF-8), and printf's text in the "C" locale, the independent reference.
#include <clocale>
#include <cstdio>
#include <string>

namespace testlocale {

struct CommaLocale {
    std::string previous = std::setlocale(LC_ALL, nullptr);
    bool active = std::setlocale(LC_ALL, "de_DE.UTF-8") || std::setlocale(LC_ALL, "de_DE.utf8");
    ~CommaLocale() { std::setlocale(LC_ALL, previous.c_str()); }
};

// printf("%.*g", digits, v) in the "C" locale, whatever the current one.
inline std::string printfC(double v, int digits = 17) {
    const std::string was = std::setlocale(LC_ALL, nullptr);
    std::setlocale(LC_ALL, "C");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    std::setlocale(LC_ALL, was.c_str());
    return buf;
}

}  // namespace testlocale
