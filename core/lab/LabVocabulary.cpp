#include "core/lab/LabVocabulary.h"

#include "core/common/Error.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace flutter::lab {

namespace {
template <class E, size_t N>
E fromWords(const std::string& s, const std::string& field, const char* const (&words)[N],
            const E (&values)[N]) {
    std::string all;
    for (size_t i = 0; i < N; ++i) {
        if (s == words[i]) return values[i];
        all += (i ? ", " : "") + std::string(words[i]);
    }
    throw InputError(field, s, "must be one of " + all);
}

}  // namespace

std::string toString(GaugeChannel c) { return c == GaugeChannel::Bending ? "bending" : "torsion"; }
std::string toString(BridgeType b) {
    return b == BridgeType::Quarter ? "quarter" : b == BridgeType::Half ? "half" : "full";
}
std::string toString(OutputUnit u) { return u == OutputUnit::Volt ? "V" : "mV/V"; }
std::string toString(VibrationMethod m) { return m == VibrationMethod::Sweep ? "sweep" : "pluck"; }
std::string toString(SeriesKind k) {
    switch (k) {
    case SeriesKind::ConstantVelocity: return "constant_velocity";
    case SeriesKind::ConstantRootAngle: return "constant_root_angle";
    case SeriesKind::AirfoilFrames: return "airfoil_frames";
    }
    return "constant_velocity";
}
std::string toString(RunStatus s) {
    return s == RunStatus::Running ? "running" : s == RunStatus::Complete ? "complete" : "aborted";
}

std::string toString(StaticLoadKind k) { return k == StaticLoadKind::Couple ? "couple" : "force"; }

GaugeChannel gaugeChannelFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"bending", "torsion"};
    static const GaugeChannel v[] = {GaugeChannel::Bending, GaugeChannel::Torsion};
    return fromWords(s, f, w, v);
}
BridgeType bridgeTypeFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"quarter", "half", "full"};
    static const BridgeType v[] = {BridgeType::Quarter, BridgeType::Half, BridgeType::Full};
    return fromWords(s, f, w, v);
}
OutputUnit outputUnitFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"mV/V", "V"};
    static const OutputUnit v[] = {OutputUnit::MilliVoltPerVolt, OutputUnit::Volt};
    return fromWords(s, f, w, v);
}
VibrationMethod vibrationMethodFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"sweep", "pluck"};
    static const VibrationMethod v[] = {VibrationMethod::Sweep, VibrationMethod::Pluck};
    return fromWords(s, f, w, v);
}
SeriesKind seriesKindFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"constant_velocity", "constant_root_angle", "airfoil_frames"};
    static const SeriesKind v[] = {SeriesKind::ConstantVelocity, SeriesKind::ConstantRootAngle,
                                   SeriesKind::AirfoilFrames};
    return fromWords(s, f, w, v);
}
RunStatus runStatusFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"running", "complete", "aborted"};
    static const RunStatus v[] = {RunStatus::Running, RunStatus::Complete, RunStatus::Aborted};
    return fromWords(s, f, w, v);
}

StaticLoadKind staticLoadKindFromString(const std::string& s, const std::string& f) {
    static const char* const w[] = {"force", "couple"};
    static const StaticLoadKind v[] = {StaticLoadKind::Force, StaticLoadKind::Couple};
    return fromWords(s, f, w, v);
}

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
static long long daysFromCivil(int y, unsigned m, unsigned d) {
    y -= m <= 2;
    const int era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = static_cast<unsigned>(y - era * 400);
    const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return static_cast<long long>(era) * 146097 + static_cast<long long>(doe) - 719468;
}

// Days of month `m` (1-12) of Gregorian year `y`.
static int daysInMonth(int y, int m) {
    static const int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
    return m == 2 && leap ? 29 : kDays[m - 1];
}

double isoTimeToSeconds(const std::string& iso, const std::string& field) {
    const char* rule = "must be an ISO 8601 UTC time YYYY-MM-DD[THH:MM:SS[.fff][Z]]";
    auto digits = [&](size_t at, size_t n) {
        if (at + n > iso.size()) throw InputError(field, iso, rule);
        int v = 0;
        for (size_t k = at; k < at + n; ++k) {
            if (iso[k] < '0' || iso[k] > '9') throw InputError(field, iso, rule);
            v = v * 10 + (iso[k] - '0');
        }
        return v;
    };
    if (iso.size() < 10 || iso[4] != '-' || iso[7] != '-') throw InputError(field, iso, rule);
    int y = digits(0, 4), mo = digits(5, 2), d = digits(8, 2);
    if (mo < 1 || mo > 12 || d < 1) throw InputError(field, iso, rule);
    if (d > daysInMonth(y, mo))
        throw InputError(field, iso,
                         "is not a day of the calendar: " + iso.substr(0, 7) + " has " +
                             std::to_string(daysInMonth(y, mo)) + " days");
    double t = 86400.0 * static_cast<double>(daysFromCivil(y, unsigned(mo), unsigned(d)));
    if (iso.size() == 10) return t;
    if (iso.size() < 19 || (iso[10] != 'T' && iso[10] != ' ') || iso[13] != ':' || iso[16] != ':')
        throw InputError(field, iso, rule);
    int h = digits(11, 2), mi = digits(14, 2), s = digits(17, 2);
    if (h > 23 || mi > 59 || s > 60) throw InputError(field, iso, rule);
    t += h * 3600.0 + mi * 60.0 + s;
    size_t k = 19;
    if (k < iso.size() && iso[k] == '.') {
        double scale = 0.1;
        ++k;
        if (k >= iso.size() || iso[k] < '0' || iso[k] > '9') throw InputError(field, iso, rule);
        while (k < iso.size() && iso[k] >= '0' && iso[k] <= '9') {
            t += (iso[k] - '0') * scale;
            scale *= 0.1;
            ++k;
        }
    }
    if (k < iso.size() && iso[k] == 'Z') ++k;
    if (k != iso.size()) throw InputError(field, iso, rule);
    return t;
}

std::string isoPlusSeconds(const std::string& iso, double seconds, const std::string& field) {
    if (!(seconds >= 0) || !std::isfinite(seconds))
        throw InputError(field + " offset [s]", InputError::str(seconds),
                         "must be a finite number of seconds ≥ 0");
    const double t = isoTimeToSeconds(iso, field) + seconds;
    const double whole = std::floor(t);
    long ms = std::lround((t - whole) * 1000.0);
    std::time_t tt = static_cast<std::time_t>(whole);
    if (ms == 1000) ++tt, ms = 0;
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[64];
    if (ms == 0)
        std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02dZ", tm.tm_year + 1900,
                      tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
    else
        std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900,
                      tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return buf;
}

std::string nowIso() {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t tt = system_clock::to_time_t(now);
    const long ms =
        static_cast<long>(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900,
                  tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return buf;
}

}  // namespace flutter::lab
