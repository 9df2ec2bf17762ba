#include "core/common/LabRecords.h"

#include "core/common/Error.h"
#include "core/common/Json.h"
#include "core/common/Units.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <set>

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

constexpr double kRightAngle = units::kPi / 2;

void requireAngle(const std::string& field, double rad) {
    requireFinite(field, rad);
    if (!(std::fabs(rad) < kRightAngle))
        throw InputError(field, InputError::str(units::radToDeg(rad)) + " deg",
                         "|angle| must be below 90 deg");
}
void requireFiniteOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requireFinite(field, *v);
}
void requirePositiveOpt(const std::string& field, const std::optional<double>& v) {
    if (v) requirePositive(field, *v);
}
void requireNonEmpty(const std::string& field, const std::string& v) {
    if (v.empty()) throw InputError(field, "", "must not be empty");
}
void requireTimeOrEmpty(const std::string& field, const std::string& v) {
    if (!v.empty()) isoTimeToSeconds(v, field);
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
    if (mo < 1 || mo > 12 || d < 1 || d > 31) throw InputError(field, iso, rule);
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

std::string nowIso() {
    using namespace std::chrono;
    const auto now = system_clock::now();
    const std::time_t tt = system_clock::to_time_t(now);
    const long ms = static_cast<long>(duration_cast<milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03ldZ", tm.tm_year + 1900,
                  tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    return buf;
}

void StrainGauge::validate() const {
    const std::string p = "strain gauge '" + serial + "' of specimen " + specimenCode + " ";
    requireNonEmpty("strain gauge specimen", specimenCode);
    requireNonEmpty(p + "serial", serial);
    requireFinite(p + "gauge factor", gaugeFactor);
    if (!(gaugeFactor > 0 && gaugeFactor <= 10))
        throw InputError(p + "gauge factor", InputError::str(gaugeFactor), "must lie in (0, 10]");
    requirePositive(p + "excitation", excitation);
    requirePositive(p + "amplifier gain", amplifierGain);
    requireFinite(p + "spanwise position", spanwisePosition);
    if (spanwisePosition < 0)
        throw InputError(p + "spanwise position", InputError::str(spanwisePosition), "must not be negative");
    requireTimeOrEmpty(p + "calibration due", calibrationDue);
}

void StaticTest::validate() const {
    const std::string p = "static test '" + label + "' of specimen " + specimenCode + " ";
    requireNonEmpty("static test specimen", specimenCode);
    requireNonEmpty(p + "label", label);
    requireTimeOrEmpty(p + "date", date);
    if (!(loadChordPosition >= 0 && loadChordPosition <= 1))  // also rejects NaN
        throw InputError(p + "load chord position", InputError::str(loadChordPosition),
                         "must lie in [0, 1] (fraction of chord from the leading edge)");
    std::set<int> seen;
    for (const auto& pt : points) {
        const std::string q = p + "point " + std::to_string(pt.sequence) + " ";
        if (!seen.insert(pt.sequence).second)
            throw InputError(q + "sequence", std::to_string(pt.sequence), "must be unique in the test");
        if (!pt.load && !pt.weights) throw InputError(q + "load", "", "needs a load or weights");
        requireFiniteOpt(q + "load", pt.load);
        if (pt.weights && !(std::isfinite(*pt.weights) && *pt.weights >= 0))
            throw InputError(q + "weights", InputError::str(*pt.weights), "must be finite and >= 0");
        requireFiniteOpt(q + "pointer leading", pt.pointerLeading);
        requireFiniteOpt(q + "pointer trailing", pt.pointerTrailing);
        requireFinite(q + "bending output", pt.bendingOutput);
        requireFinite(q + "torsion output", pt.torsionOutput);
        requireFiniteOpt(q + "deflection", pt.deflection);
        if (pt.twist) requireAngle(q + "twist", *pt.twist);
    }
}

void Calibration::validate() const {
    const std::string p = "calibration of specimen " + specimenCode + " " + toString(channel) + " ";
    requireNonEmpty("calibration specimen", specimenCode);
    for (auto [name, v] : {std::pair<const char*, double>{"slope", slope}, {"intercept", intercept},
                           {"slope std error", slopeStdError}, {"intercept std error", interceptStdError},
                           {"residual std error", residualStdError}, {"R^2", rSquared}})
        requireFinite(p + name, v);
    if (slope == 0) throw InputError(p + "slope", "0", "must not be zero");
    if (slopeStdError < 0 || interceptStdError < 0 || residualStdError < 0)
        throw InputError(p + "std errors", InputError::str(std::min(slopeStdError, interceptStdError)),
                         "must not be negative");
    if (!(rSquared >= 0 && rSquared <= 1))
        throw InputError(p + "R^2", InputError::str(rSquared), "must lie in [0, 1]");
    if (n < 2) throw InputError(p + "n", std::to_string(n), "must be at least 2");
    if (!points.empty() && static_cast<int>(points.size()) != n)
        throw InputError(p + "points", std::to_string(points.size()), "must number n = " + std::to_string(n));
    for (const auto& [x, y] : points) {
        requireFinite(p + "point x", x);
        requireFinite(p + "point y", y);
    }
    requireTimeOrEmpty(p + "date", date);
}

void VibrationTest::validate() const {
    const std::string p = "vibration test of specimen " + specimenCode + " ";
    requireNonEmpty("vibration test specimen", specimenCode);
    requireTimeOrEmpty(p + "date", date);
    for (const auto& m : modes) {
        const std::string q = p + "mode '" + m.label + "' ";
        requireNonEmpty(p + "mode label", m.label);
        requirePositive(q + "frequency", m.frequency);
        if (m.dampingRatio && !(std::isfinite(*m.dampingRatio) && *m.dampingRatio >= 0 && *m.dampingRatio < 1))
            throw InputError(q + "damping ratio", InputError::str(*m.dampingRatio), "must lie in [0, 1)");
        for (const auto& n : m.nodeLine) {
            requireFinite(q + "node-line spanwise", n.spanwise);
            requireFinite(q + "node-line chordwise", n.chordwise);
        }
        for (const auto& sp : m.shapePoints) {
            requireFinite(q + "shape point x", sp.x);
            requireFinite(q + "shape point y", sp.y);
            requireFinite(q + "shape point amplitude", sp.amplitude);
        }
    }
}

void TestSeries::validate() const {
    const std::string p = "series '" + name + "' ";
    requireNonEmpty("series name", name);
    if (kind != SeriesKind::AirfoilFrames) requireNonEmpty(p + "specimen", specimenCode);
    requireTimeOrEmpty(p + "date", date);
    Json o;
    try {
        o = Json::parse(modelOptionsJson);
    } catch (const InputError& e) {
        throw InputError(p + "model options", modelOptionsJson, std::string("must be JSON: ") + e.what());
    }
    if (!o.isObject()) throw InputError(p + "model options", modelOptionsJson, "must be a JSON object");
}

void WindTunnelRun::validate() const {
    const std::string p = "run " + std::to_string(sequence) + " ";
    if (sequence < 0) throw InputError(p + "sequence", std::to_string(sequence), "must not be negative");
    requireNonEmpty(p + "started at", startedAt);
    const double t0 = isoTimeToSeconds(startedAt, p + "started at");
    if (!endedAt.empty() && isoTimeToSeconds(endedAt, p + "ended at") < t0)
        throw InputError(p + "ended at", endedAt, "must not precede started at " + startedAt);
    if (status == RunStatus::Complete && endedAt.empty())
        throw InputError(p + "ended at", "", "a complete run needs an end time");
    if (status == RunStatus::Aborted && abortReason.empty())
        throw InputError(p + "abort reason", "", "an aborted run needs a reason");
    requireFinite(p + "velocity", velocity);
    if (velocity < 0) throw InputError(p + "velocity", InputError::str(velocity), "must not be negative");
    requireFiniteOpt(p + "manometer reading", manometerReading);
    requirePositiveOpt(p + "air temperature", airTemperature);
    requirePositiveOpt(p + "air pressure", airPressure);
    requirePositiveOpt(p + "air density", airDensity);
    requireAngle(p + "root angle", rootAngle);
    for (auto [name, v] : {std::pair<const char*, const std::optional<double>*>{"zero bending before", &zeroBendingBefore},
                           {"zero torsion before", &zeroTorsionBefore}, {"zero bending after", &zeroBendingAfter},
                           {"zero torsion after", &zeroTorsionAfter}, {"mean bending", &meanBending},
                           {"mean torsion", &meanTorsion}, {"tip deflection mean", &tipDeflectionMean}})
        requireFiniteOpt(p + name, *v);
    for (auto [name, v] : {std::pair<const char*, const std::optional<double>*>{"oscillatory bending", &oscBending},
                           {"oscillatory torsion", &oscTorsion}, {"tip deflection amplitude", &tipDeflectionAmplitude},
                           {"tip twist amplitude", &tipTwistAmplitude}})
        if (*v && !(std::isfinite(**v) && **v >= 0))
            throw InputError(p + name, InputError::str(**v), "must be finite and >= 0");
    if (tipTwistMean) requireAngle(p + "tip twist mean", *tipTwistMean);
    if (tipTwistAmplitude) requireAngle(p + "tip twist amplitude", *tipTwistAmplitude);
    requirePositiveOpt(p + "frequency", frequency);
}

void validateRunSequence(const std::vector<WindTunnelRun>& runs) {
    std::vector<const WindTunnelRun*> order;
    for (const auto& r : runs) order.push_back(&r);
    std::stable_sort(order.begin(), order.end(),
                     [](auto* a, auto* b) { return a->sequence < b->sequence; });
    std::set<int> seen;
    const WindTunnelRun* prev = nullptr;
    for (const auto* rp : order) {
        const auto& r = *rp;
        r.validate();
        if (!seen.insert(r.sequence).second)
            throw InputError("run " + std::to_string(r.sequence) + " sequence", std::to_string(r.sequence),
                             "must be unique in the series");
        if (prev && r.sequence > prev->sequence &&
            isoTimeToSeconds(r.startedAt, "") < isoTimeToSeconds(prev->startedAt, ""))
            throw InputError("run " + std::to_string(r.sequence) + " started at", r.startedAt,
                             "time stamps must be monotone: run " + std::to_string(prev->sequence) +
                                 " started at " + prev->startedAt);
        prev = &r;
    }
}

void TimeHistory::validate() const {
    const std::string p = "time history '" + channel + "' of run id " + std::to_string(runId) + " ";
    requireNonEmpty("time history channel", channel);
    requirePositive(p + "sample rate", sampleRate);
    for (size_t i = 0; i < samples.size(); ++i)
        if (!std::isfinite(samples[i]))
            throw InputError(p + "sample " + std::to_string(i), InputError::str(samples[i]), "must be finite");
}

}  // namespace flutter::lab
