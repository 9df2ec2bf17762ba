#include "db/RecordCheck.h"

#include "core/common/Error.h"
#include "db/CalibrationRepository.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunIdentificationRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/TimeHistoryRepository.h"
#include "db/VibrationRepository.h"

namespace flutter::db {

namespace {
template <class F> void check(std::vector<RecordProblem>& out, const std::string& record, F f) {
    try {
        f();
    } catch (const InputError& e) {
        out.push_back({record, e.what()});
    }
}

void checkRuns(Connection& c, std::vector<RecordProblem>& out) {
    RunRepository rr(c);
    TimeHistoryRepository th(c);
    for (const auto& s : SeriesRepository(c).all()) {
        const auto runs = rr.forSeries(s.id);
        check(out, "runs of series '" + s.name + "'", [&] { lab::validateRunSequence(runs); });
        for (const auto& r : runs) {
            const std::string what = "run id " + std::to_string(r.id);
            check(out, what, [&] { rr.checkRules(r); });
            for (const auto& ch : th.channels(r.id))
                check(out, what + " time history '" + ch + "'", [&] {
                    try {  // its chunks: contiguous, each and all of the length they say
                        th.load(r.id, ch)->validate();
                    } catch (const DbError& e) {
                        throw InputError("stored samples", ch, e.what());
                    }
                });
            check(out, what + " identified modes", [&] {
                if (const auto id = RunIdentificationRepository(c).forRun(r.id)) id->validate();
            });
        }
    }
}
}  // namespace

std::vector<RecordProblem> checkRecords(Connection& c) {
    std::vector<RecordProblem> out;
    const auto lib = MaterialRepository(c).library();
    for (const auto& m : lib.plies) check(out, "material '" + m.name + "'", [&] { m.validate(); });
    for (const auto& m : lib.isotropic)
        check(out, "material '" + m.name + "'", [&] { m.validate(); });
    for (const auto& s : SpecimenRepository(c).all())
        check(out, "specimen " + s.code, [&] { s.validate(); });
    for (const auto& g : GaugeRepository(c).all())
        check(out, "strain gauge id " + std::to_string(g.id), [&] { g.validate(); });
    for (const auto& k : CalibrationRepository(c).all())
        check(out, "calibration id " + std::to_string(k.id), [&] { k.validate(); });
    for (const auto& t : StaticTestRepository(c).all())
        check(out, "static test id " + std::to_string(t.id), [&] { t.validate(); });
    for (const auto& t : VibrationRepository(c).all())
        check(out, "vibration test id " + std::to_string(t.id), [&] { t.validate(); });
    for (const auto& s : SeriesRepository(c).all())
        check(out, "series '" + s.name + "'", [&] { s.validate(); });
    checkRuns(c, out);
    return out;
}

}  // namespace flutter::db
