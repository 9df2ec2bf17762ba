#pragma once
// Sample records of every kind, for the repository, JSON and migration tests.
#include "core/common/Units.h"
#include "core/lab/LabRecords.h"
#include "core/laminate/Material.h"
#include "core/structure/Specimen.h"
#include "db/CalibrationRepository.h"
#include "db/GaugeRepository.h"
#include "db/MaterialRepository.h"
#include "db/RunRepository.h"
#include "db/SeriesRepository.h"
#include "db/SpecimenRepository.h"
#include "db/StaticTestRepository.h"
#include "db/VibrationRepository.h"

#include <map>
#include <string>
#include <vector>

namespace dbtest {

// Awkward text that must survive every round trip byte for byte.
inline const std::string kNasty =
    "He said \"flutter\", then left;\nline 2, <script>alert('x')</script> µm 翼 Ωé";

// Copies the rows of `tables` (fixed names, parents first) from `from` into `to`, the columns
// `to` has: how the migration tests build a database as an older schema held it, with records
// the current repositories wrote into a latest-schema file (the repositories write only the
// latest schema). `to` may be a file or a server.
inline void copyRowsIntoOlderSchema(flutter::db::Connection& from, flutter::db::Connection& to,
                                    const std::vector<std::string>& tables) {
    using flutter::db::Statement;
    for (const auto& t : tables) {
        std::vector<std::string> cols;
        std::map<std::string, std::string> typeOf;  // the source's declared types
        {
            Statement st(from, "SELECT name, upper(type) FROM pragma_table_info(?)");
            st.bind(1, t);
            while (st.step()) typeOf[st.getText(0)] = st.getText(1);
        }
        {
            Statement st(to, to.backend() == flutter::db::Backend::Sqlite
                                 ? "SELECT name FROM pragma_table_info(?) ORDER BY cid"
                                 : "SELECT column_name::text FROM information_schema.columns"
                                   " WHERE table_schema = current_schema() AND table_name = ?"
                                   " ORDER BY ordinal_position");
            st.bind(1, t);
            while (st.step()) cols.push_back(st.getText(0));
        }
        std::string names, marks;
        for (const auto& c : cols) {
            names += (names.empty() ? "" : ", ") + c;
            marks += marks.empty() ? "?" : ", ?";
        }
        Statement read(from, ("SELECT " + names + " FROM " + t + " ORDER BY rowid").c_str());
        Statement write(to,
                        ("INSERT INTO " + t + "(" + names + ") VALUES (" + marks + ")").c_str());
        while (read.step()) {
            for (int i = 0; i < static_cast<int>(cols.size()); ++i) {
                const std::string& type = typeOf[cols[i]];
                if (read.isNull(i))
                    write.bind(i + 1, nullptr);
                else if (type == "REAL")
                    write.bind(i + 1, read.getDouble(i));  // exact, as text would not be
                else if (type == "INTEGER")
                    write.bind(i + 1, read.getInt(i));
                else
                    write.bind(i + 1, read.getText(i));
            }
            write.run();
        }
    }
}

inline void fillBundled(flutter::db::Connection& c) {
    flutter::db::MaterialRepository mr(c);
    for (const auto& m : flutter::laminate::MaterialLibrary::bundled().plies) mr.insert(m);
    for (const auto& m : flutter::laminate::MaterialLibrary::bundled().isotropic) mr.insert(m);
    flutter::db::SpecimenRepository sr(c);
    for (const auto& s : flutter::structure::bundledSpecimens()) sr.insert(s);
}

inline flutter::lab::StrainGauge gauge(const std::string& code, const std::string& serial) {
    flutter::lab::StrainGauge g;
    g.specimenCode = code;
    g.serial = serial;
    g.model = "CEA-06-125UW-350";
    g.gaugeFactor = 2.09;
    g.bridge = flutter::lab::BridgeType::Half;
    g.excitation = 5;
    g.amplifierGain = 100;
    g.spanwisePosition = 0.0125;
    g.location = kNasty;
    g.calibrationDue = "2027-01-31";
    return g;
}

inline flutter::lab::StaticTest staticTest(const std::string& code) {
    flutter::lab::StaticTest t;
    t.specimenCode = code;
    t.label = "bending 1";
    t.date = "2026-02-01";
    t.operatorName = "J. Dunn";
    t.notes = kNasty;
    for (int i = 0; i < 4; ++i) {
        flutter::lab::StaticTestPoint p;
        p.sequence = i;
        p.weights = 0.05 * i;
        p.pointerLeading = 0.001 * i;
        p.pointerTrailing = 0.0011 * i;
        p.bendingOutput = 0.123 * i;
        p.torsionOutput = -0.01 * i;
        p.deflection = 0.00105 * i;
        p.twist = i ? std::optional<double>(0.002 * i) : std::nullopt;
        t.points.push_back(p);
    }
    return t;
}

inline flutter::lab::Calibration calibration(const std::string& code, double slope) {
    flutter::lab::Calibration k;
    k.specimenCode = code;
    k.slope = slope;
    k.intercept = 1e-5;
    k.slopeStdError = 1e-4;
    k.interceptStdError = 2e-6;
    k.rSquared = 0.9991;
    k.residualStdError = 3e-6;
    k.n = 3;
    k.points = {{0, 0}, {0.1, 0.1 * slope}, {0.2, 0.2 * slope}};
    k.operatorName = "K. Dugundji";
    k.date = "2026-02-02";
    return k;
}

inline flutter::lab::VibrationTest vibration(const std::string& code) {
    flutter::lab::VibrationTest v;
    v.specimenCode = code;
    v.method = flutter::lab::VibrationMethod::Pluck;
    v.date = "2026-02-03";
    v.modes = {{"1B", 4.5, 0.012, {}},
               {"1T", 37.2, std::nullopt, {{0.1, 0.02}, {0.2, 0.025}, {0.3, 0.03}}}};
    return v;
}

inline flutter::lab::TestSeries series(const std::string& code, const std::string& name) {
    flutter::lab::TestSeries s;
    s.name = name;
    s.specimenCode = code;
    s.kind = flutter::lab::SeriesKind::ConstantRootAngle;
    s.tunnel = "MIT Acoustic";
    s.date = "2026-03-01";
    s.operatorName = "J. Dunn";
    s.modelOptionsJson = R"({"aero":"onera","modes":3})";
    s.notes = kNasty;
    return s;
}

inline flutter::lab::WindTunnelRun run(std::int64_t seriesId, int seq) {
    flutter::lab::WindTunnelRun r;
    r.seriesId = seriesId;
    r.sequence = seq;
    char buf[40];
    std::snprintf(buf, sizeof buf, "2026-03-01T10:%02d:%02d.250Z", seq / 60 % 60, seq % 60);
    r.startedAt = buf;
    r.endedAt = buf;
    r.status = flutter::lab::RunStatus::Complete;
    r.velocity = 10 + 0.5 * seq;
    r.manometerReading = 0.25 * seq;
    r.manometerUnit = "inH2O";
    r.airTemperature = 293.15;
    r.airPressure = 101325;
    r.airDensity = 1.2;
    r.rootAngle = flutter::units::degToRad(8);
    r.zeroBendingBefore = 0.001, r.zeroTorsionBefore = -0.002, r.zeroBendingAfter = 0.0012;
    r.meanBending = 0.5, r.meanTorsion = 0.1, r.oscBending = 0.05, r.oscTorsion = 0.02;
    r.tipDeflectionMean = 0.01, r.tipDeflectionAmplitude = 0.002, r.tipTwistMean = 0.03,
    r.tipTwistAmplitude = 0.01;
    r.flutterObserved = seq % 2 == 1;
    r.frequency = seq % 2 ? std::optional<double>(6.5) : std::nullopt;
    r.notes = seq == 1 ? kNasty : "";
    return r;
}

}  // namespace dbtest
