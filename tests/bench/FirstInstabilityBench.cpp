// The first-instability boundary (model.md §11 "first instability", core/aeroelastic/
// FirstInstability.h) beside the continued-branch boundary of AeroelasticBench.cpp
// (BM_FlutterBoundary41): the [0_2/90]s plate P-0290 (2 modes, model.md §6 defaults) over
// θ_R = 0:0.5:20° (41 angles). Target: ≤ 0.3 s for the 41 angles with the default (tracked)
// eigenvalues, the onsets bisected to 0.01 m/s. Also the same with the dense eigenvalues of the
// finite-difference Jacobian at every point (the reference method), one angle alone, and the
// full stability boundary (every onset, the HB branch started at each and the continued one).
//
// With FLUTTERLAB_VALIDATION_TABLE set to a file name, BM_FirstInstabilityTenSpecimens also
// writes the markdown table of docs/validation-aeroelastic.md (first instability of the ten
// bundled specimens at 0, 1, 2, 5, 10, 15, 20°: speed, frequency, kind) to it.
#include "core/aeroelastic/FirstInstability.h"
#include "core/aeroelastic/StabilityBoundary.h"
#include "core/common/Units.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace flutter;
using namespace flutter::aeroelastic;
using flutter::units::degToRad;

namespace {
const AeroelasticModel& plate() {
    static const AeroelasticModel m(structure::bundledSpecimen("P-0290"), {});
    return m;
}

std::vector<double> angles41() {
    std::vector<double> a;
    for (int i = 0; i <= 40; ++i) a.push_back(degToRad(0.5 * i));
    return a;
}

void countOnsets(benchmark::State& s, const FirstInstabilityBoundary& r) {
    int evaluations = 0, found = 0;
    for (const auto& p : r.points) {
        evaluations += p.evaluations;
        found += p.first() != nullptr;
    }
    s.counters["angles_with_onset"] = found;
    s.counters["linearisations_per_angle"] = double(evaluations) / double(r.points.size());
    if (r.points.size() > 20 && r.points[20].first()) {
        s.counters["onset_10deg_mps"] = r.points[20].first()->velocity;
        s.counters["onset_10deg_hz"] = r.points[20].first()->frequencyHz;
    }
}
}  // namespace

static void BM_FirstInstabilityBoundary41(benchmark::State& s) {
    const std::vector<double> a = angles41();
    FirstInstabilityBoundary r;
    for (auto _ : s) benchmark::DoNotOptimize(r = firstInstabilityBoundary(plate(), a));
    countOnsets(s, r);
}
BENCHMARK(BM_FirstInstabilityBoundary41)->Unit(benchmark::kMillisecond);

static void BM_FirstInstabilityBoundary41Dense(benchmark::State& s) {
    const std::vector<double> a = angles41();
    FirstInstabilityOptions o;
    o.method = EigenvalueMethod::Dense;
    FirstInstabilityBoundary r;
    for (auto _ : s) benchmark::DoNotOptimize(r = firstInstabilityBoundary(plate(), a, o));
    countOnsets(s, r);
}
BENCHMARK(BM_FirstInstabilityBoundary41Dense)->Unit(benchmark::kMillisecond)->Iterations(1);

static void BM_FirstInstabilityOneAngle(benchmark::State& s) {
    const UgResult ug = analyzeUg(plate());
    FirstInstabilityResult r;
    for (auto _ : s)
        benchmark::DoNotOptimize(r = firstInstability(plate(), degToRad(double(s.range(0))), ug));
    s.counters["linearisations"] = r.evaluations;
    if (r.first()) s.counters["onset_mps"] = r.first()->velocity;
}
BENCHMARK(BM_FirstInstabilityOneAngle)->Arg(2)->Arg(10)->Unit(benchmark::kMillisecond);

static void BM_StabilityBoundary41(benchmark::State& s) {
    const std::vector<double> a = angles41();
    StabilityBoundaryResult r;
    for (auto _ : s) benchmark::DoNotOptimize(r = stabilityBoundary(plate(), a));
    int branches = 0;
    for (const auto& p : r.points) branches += int(p.branches.size());
    s.counters["branches"] = branches;
}
BENCHMARK(BM_StabilityBoundary41)->Unit(benchmark::kMillisecond)->Iterations(1);

// The validation table: the ten bundled specimens at the docs' root angles.
static void BM_FirstInstabilityTenSpecimens(benchmark::State& s) {
    const char* codes[] = {"P-0290", "P-9002", "P+1520", "P-1520", "P-3020",
                           "W-0290", "W-9002", "W+1520", "W-1520", "W-3020"};
    const std::vector<double> deg{0, 1, 2, 5, 10, 15, 20};
    std::vector<double> a;
    for (double d : deg) a.push_back(degToRad(d));
    std::string table;
    for (auto _ : s) {
        table = "| specimen |";
        for (double d : deg) table += " " + std::to_string(int(d)) + "° |";
        table += "\n|---|";
        for (size_t i = 0; i < deg.size(); ++i) table += "---|";
        table += "\n";
        for (const char* code : codes) {
            const AeroelasticModel m(structure::bundledSpecimen(code), {});
            const FirstInstabilityBoundary r = firstInstabilityBoundary(m, a);
            table += std::string("| ") + code + " |";
            for (const auto& p : r.points) {
                char cell[96];
                const InstabilityOnset* f = p.first();
                if (f && f->hopf)
                    std::snprintf(cell, sizeof cell, " %.2f / %.1f %s%s |", f->velocity,
                                  f->frequencyHz, toString(f->kind).c_str(),
                                  f->smooth ? "" : " (non-smooth)");
                else if (f)
                    std::snprintf(cell, sizeof cell, " %.2f / — %s |", f->velocity,
                                  toString(f->kind).c_str());
                else
                    std::snprintf(cell, sizeof cell, " none to %.1f |", p.sweptTo);
                table += cell;
            }
            table += "\n";
        }
    }
    if (const char* path = std::getenv("FLUTTERLAB_VALIDATION_TABLE")) {
        if (FILE* f = std::fopen(path, "w")) {
            std::fputs(table.c_str(), f);
            std::fclose(f);
        }
    }
}
BENCHMARK(BM_FirstInstabilityTenSpecimens)->Unit(benchmark::kMillisecond)->Iterations(1);
