#include "core/lab/RunRecords.h"

#include "core/common/Error.h"
#include "core/io/Json.h"
#include "core/lab/FieldRules.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace flutter::lab {

void TestSeries::validate() const {
    const std::string p = "series '" + name + "' ";
    requireNonEmpty("series name", name);
    requireName("series name", name);
    if (kind != SeriesKind::AirfoilFrames) requireNonEmpty(p + "specimen", specimenCode);
    requireName(p + "specimen", specimenCode, false);
    requireName(p + "tunnel", tunnel, false);
    requireName(p + "operator", operatorName, false);
    requireNotes(p + "notes", notes);
    requireTimeOrEmpty(p + "date", date);
    Json o;
    try {
        o = Json::parse(modelOptionsJson);
    } catch (const InputError& e) {
        throw InputError(p + "model options", modelOptionsJson,
                         std::string("must be JSON: ") + e.what());
    }
    if (!o.isObject())
        throw InputError(p + "model options", modelOptionsJson, "must be a JSON object");
}

void WindTunnelRun::validate() const {
    const std::string p = "run " + std::to_string(sequence) + " ";
    if (sequence < 0)
        throw InputError(p + "sequence", std::to_string(sequence), "must not be negative");
    requireNonEmpty(p + "started at", startedAt);
    const double t0 = isoTimeToSeconds(startedAt, p + "started at");
    if (!endedAt.empty() && isoTimeToSeconds(endedAt, p + "ended at") < t0)
        throw InputError(p + "ended at", endedAt, "must not precede started at " + startedAt);
    if (status == RunStatus::Complete && endedAt.empty())
        throw InputError(p + "ended at", "", "a complete run needs an end time");
    if (status == RunStatus::Aborted && abortReason.empty())
        throw InputError(p + "abort reason", "", "an aborted run needs a reason");
    requireNotes(p + "abort reason", abortReason);
    requireName(p + "specimen", specimenCode, false);
    requireName(p + "manometer unit", manometerUnit, false);
    requireNotes(p + "notes", notes);
    requireFinite(p + "velocity", velocity);
    if (velocity < 0)
        throw InputError(p + "velocity", InputError::str(velocity), "must not be negative");
    requireFiniteOpt(p + "manometer reading", manometerReading);
    requirePositiveOpt(p + "air temperature", airTemperature);
    requirePositiveOpt(p + "air pressure", airPressure);
    requirePositiveOpt(p + "air density", airDensity);
    requireAngle(p + "root angle", rootAngle);
    for (auto [name, v] : {std::pair<const char*, const std::optional<double>*>{
                               "zero bending before", &zeroBendingBefore},
                           {"zero torsion before", &zeroTorsionBefore},
                           {"zero bending after", &zeroBendingAfter},
                           {"zero torsion after", &zeroTorsionAfter},
                           {"mean bending", &meanBending},
                           {"mean torsion", &meanTorsion},
                           {"tip deflection mean", &tipDeflectionMean}})
        requireFiniteOpt(p + name, *v);
    for (auto [name, v] :
         {std::pair<const char*, const std::optional<double>*>{"oscillatory bending", &oscBending},
          {"oscillatory torsion", &oscTorsion},
          {"tip deflection amplitude", &tipDeflectionAmplitude},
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
            throw InputError("run " + std::to_string(r.sequence) + " sequence",
                             std::to_string(r.sequence), "must be unique in the series");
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
    requireName("time history channel", channel);
    requireName(p + "unit", unit, false);
    requirePositive(p + "sample rate", sampleRate);
    for (size_t i = 0; i < samples.size(); ++i)
        if (!std::isfinite(samples[i]))
            throw InputError(p + "sample " + std::to_string(i), InputError::str(samples[i]),
                             "must be finite");
}

}  // namespace flutter::lab
