#include "db/RepoSupport.h"

#include "db/Backend.h"

#include "flutterlab/Version.h"

#include "core/common/Error.h"
#include "core/io/NumberText.h"

#include <map>
#include <mutex>
#include <set>

namespace flutter::db {

std::string softwareVersion() { return std::string(kVersion) + "+" + kGitHash; }

namespace {
thread_local std::string fixedWriteTime;  // empty: the clock
}

std::string writeTime() { return fixedWriteTime.empty() ? lab::nowIso() : fixedWriteTime; }

ScopedWriteTime::ScopedWriteTime(std::string iso) : previous_(std::move(fixedWriteTime)) {
    lab::isoTimeToSeconds(iso, "fixed write time");  // InputError when malformed
    fixedWriteTime = std::move(iso);
}
ScopedWriteTime::~ScopedWriteTime() { fixedWriteTime = std::move(previous_); }

std::int64_t specimenIdOf(Connection& c, const std::string& code, const std::string& field) {
    Statement st(c, "SELECT id FROM specimens WHERE code = ?");
    st.bind(1, code);
    if (!st.step()) throw InputError(field, code, "is not a specimen in the database");
    return st.getInt(0);
}

std::string specimenCodeOf(Connection& c, std::int64_t id) {
    Statement st(c, "SELECT code FROM specimens WHERE id = ?");
    st.bind(1, id);
    return st.step() ? st.getText(0) : std::string();
}

std::int64_t materialIdOf(Connection& c, const std::string& name, const std::string& field) {
    Statement st(c, "SELECT id FROM materials WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) throw InputError(field, name, "is not a material in the database");
    return st.getInt(0);
}

void removeMetadata(Connection& c, const std::string& entity, std::int64_t id) {
    Statement st(c, "DELETE FROM metadata WHERE entity = ? AND entity_id = ?");
    st.bindAll(entity, id).run();
}

void deleteRow(Connection& c, const char* table, std::int64_t id) {
    Transaction tx(c);
    Statement del(c, (std::string("DELETE FROM ") + table + " WHERE id = ?").c_str());
    del.bind(1, id).run();
    removeMetadata(c, table, id);
    tx.commit();
}

std::string dependentsOf(Connection& c, std::int64_t id,
                         const std::vector<std::pair<std::string, std::string>>& queries) {
    std::string out;
    for (const auto& [label, sql] : queries) {
        Statement st(c, sql.c_str());
        st.bind(1, id);
        std::string names;
        int n = 0;
        while (st.step()) {
            if (n < 10) names += (n ? ", " : "") + st.getText(0);
            ++n;
        }
        if (n > 10) names += ", ... (" + std::to_string(n) + " in all)";
        if (n) out += (out.empty() ? "" : "; ") + label + " " + names;
    }
    return out;
}

namespace {
// Builds a fingerprint: each field as its length and exact text, so that no two different
// records give the same text.
class Print {
public:
    Print& operator<<(const std::string& v) {
        s_ += std::to_string(v.size()) + ':' + v + ';';
        return *this;
    }
    Print& operator<<(const char* v) { return *this << std::string(v); }
    Print& operator<<(double v) { return *this << numtext::shortest(v); }
    Print& operator<<(const std::optional<double>& v) { return v ? *this << *v : *this << "null"; }
    Print& operator<<(std::int64_t v) { return *this << numtext::integer(v); }
    Print& operator<<(int v) { return *this << static_cast<std::int64_t>(v); }
    Print& operator<<(bool v) { return *this << (v ? "1" : "0"); }
    std::string str() const { return s_; }

private:
    std::string s_;
};

std::mutex replacedMutex;
// (connection handle and file, record) -> the versions an update replaced while invalid.
std::map<std::pair<std::string, std::string>, std::set<std::string>> replaced;

std::pair<std::string, std::string> replacedKey(Connection& c, const std::string& record) {
    return {c.impl().identity(), record};
}
}  // namespace

std::string fingerprint(const structure::Specimen& s) {
    Print p;
    p << s.code << s.layup << structure::toString(s.kind) << s.freeLength << s.chord << s.plies
      << s.plyMaterial << s.fairing << s.fairingMaterial << s.fairingStart << s.thicknessRatio
      << s.measuredThickness << s.measuredMass << s.cubicTorsionStiffness
      << s.cubicTorsionProvenance << s.notes;
    return p.str();
}
std::string fingerprint(const laminate::PlyMaterial& m) {
    Print p;
    p << m.name << m.E_L << m.E_T << m.nu_LT << m.G_LT << m.density << m.plyThickness
      << laminate::toString(m.status) << m.source;
    return p.str();
}
std::string fingerprint(const laminate::IsotropicMaterial& m) {
    Print p;
    p << m.name << m.E << m.nu << m.G << m.density << laminate::toString(m.status) << m.source;
    return p.str();
}
std::string fingerprint(const lab::StrainGauge& g) {
    Print p;
    p << g.id << g.specimenCode << lab::toString(g.channel) << g.model << g.serial << g.gaugeFactor
      << lab::toString(g.bridge) << g.excitation << g.amplifierGain << g.spanwisePosition
      << g.location << g.calibrationDue;
    return p.str();
}
std::string fingerprint(const lab::StaticTest& t) {
    Print p;
    p << t.id << t.specimenCode << t.label << t.date << t.operatorName << lab::toString(t.loadKind)
      << t.loadChordPosition << lab::toString(t.outputUnit) << t.notes << t.simulated
      << static_cast<std::int64_t>(t.points.size());
    for (const auto& q : t.points)
        p << q.sequence << q.load << q.weights << q.pointerLeading << q.pointerTrailing
          << q.bendingOutput << q.torsionOutput << q.deflection << q.twist;
    return p.str();
}
std::string fingerprint(const lab::VibrationTest& t) {
    Print p;
    p << t.id << t.specimenCode << lab::toString(t.method) << t.date << t.operatorName << t.notes
      << t.simulated << static_cast<std::int64_t>(t.modes.size());
    for (const auto& m : t.modes) {
        p << m.label << m.frequency << m.dampingRatio
          << static_cast<std::int64_t>(m.nodeLine.size());
        for (const auto& n : m.nodeLine) p << n.spanwise << n.chordwise;
        p << static_cast<std::int64_t>(m.shapePoints.size());
        for (const auto& sp : m.shapePoints) p << sp.x << sp.y << sp.amplitude;
    }
    return p.str();
}
std::string fingerprint(const lab::TestSeries& s) {
    Print p;
    p << s.id << s.name << s.specimenCode << lab::toString(s.kind) << s.tunnel << s.date
      << s.operatorName << s.modelOptionsJson << s.notes << s.simulated;
    return p.str();
}
std::string fingerprint(const lab::WindTunnelRun& r) {
    Print p;
    p << r.id << r.seriesId << r.sequence << r.startedAt << r.endedAt << lab::toString(r.status)
      << r.abortReason << r.velocity << r.manometerReading << r.manometerUnit << r.airTemperature
      << r.airPressure << r.airDensity << r.rootAngle << lab::toString(r.outputUnit);
    for (const auto* v :
         {&r.zeroBendingBefore, &r.zeroTorsionBefore, &r.zeroBendingAfter, &r.zeroTorsionAfter,
          &r.meanBending, &r.meanTorsion, &r.oscBending, &r.oscTorsion, &r.tipDeflectionMean,
          &r.tipDeflectionAmplitude, &r.tipTwistMean, &r.tipTwistAmplitude})
        p << *v;
    p << r.flutterObserved << r.divergenceObserved << r.frequency << r.simulated
      << r.bendingCalibrationId << r.torsionCalibrationId << r.notes;
    return p.str();
}

bool isReplacedVersion(Connection& c, const std::string& record, const std::string& print) {
    std::lock_guard<std::mutex> lock(replacedMutex);
    const auto it = replaced.find(replacedKey(c, record));
    return it != replaced.end() && it->second.count(print) > 0;
}

void rememberReplacedVersion(Connection& c, const std::string& record, const std::string& print) {
    std::lock_guard<std::mutex> lock(replacedMutex);
    replaced[replacedKey(c, record)].insert(print);
}

void rethrowConstraint(const DbError& e, const std::string& field, const std::string& value) {
    const std::string w = e.what();
    // SQLite names the constraint in its message; a server gives the SQLSTATE (class 23:
    // integrity constraint violation, 23505 unique).
    if (w.find("UNIQUE") != std::string::npos || e.sqlState() == "23505")
        throw InputError(field, value, "already exists in the database");
    if (w.find("constraint") != std::string::npos || w.find("immutable") != std::string::npos ||
        e.sqlState().rfind("23", 0) == 0)
        throw InputError(field, value, "violates a database rule: " + w);
    throw e;
}

}  // namespace flutter::db
