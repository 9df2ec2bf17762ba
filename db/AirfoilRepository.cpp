#include "db/AirfoilRepository.h"

#include "core/common/Error.h"
#include "db/RepoSupport.h"

#include <cmath>

namespace flutter::db {

using aero::AirfoilFrame;

void validateAirfoilFrame(const AirfoilFrame& f) {
    const std::string p = "airfoil frame '" + f.name + "' ";
    if (f.name.empty()) throw InputError("airfoil frame name", "", "must not be empty");
    requirePositive(p + "chord", f.chord);
    requireFinite(p + "mach", f.mach);
    if (!(f.mach >= 0 && f.mach < 1))
        throw InputError(p + "mach", InputError::str(f.mach), "must lie in [0, 1)");
    requireFinite(p + "reduced frequency", f.reducedFrequency);
    if (f.reducedFrequency < 0)
        throw InputError(p + "reduced frequency", InputError::str(f.reducedFrequency),
                         "must not be negative");
    for (auto [n, v] : {std::pair<const char*, double>{"alpha mean", f.alphaMeanDeg},
                        {"alpha amplitude", f.alphaAmplitudeDeg}}) {
        requireFinite(p + n + " [deg]", v);
        if (!(std::fabs(v) < 90))
            throw InputError(p + n + " [deg]", InputError::str(v), "|angle| must be below 90 deg");
    }
    for (const auto* loop : {&f.cl, &f.cm, &f.cd})
        for (const auto& pt : *loop) {
            requireFinite(p + "loop alpha [deg]", pt.alphaDeg);
            requireFinite(p + "loop value", pt.value);
            if (!(std::fabs(pt.alphaDeg) < 90))
                throw InputError(p + "loop alpha [deg]", InputError::str(pt.alphaDeg),
                                 "|angle| must be below 90 deg");
        }
}

std::int64_t AirfoilRepository::insertFrame(const AirfoilFrame& f, std::int64_t seriesId) {
    validateAirfoilFrame(f);
    const std::string v = softwareVersion(), w = writeTime();
    Transaction tx(c_);
    Statement st(c_,
                 "INSERT INTO airfoil_frames(name, series_id, description, source, chord_m, mach,"
                 " reduced_frequency, alpha_mean_deg, alpha_amplitude_deg, sw_version, written_at)"
                 " VALUES (?,?,?,?,?,?,?,?,?,?,?)");
    st.bindAll(f.name, nullptr, f.description, f.source, f.chord, f.mach, f.reducedFrequency,
               f.alphaMeanDeg, f.alphaAmplitudeDeg, v, w);
    st.bindId(2, seriesId);
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "airfoil frame name", f.name);
    }
    const std::int64_t id = c_.lastInsertId();
    Statement pt(c_, "INSERT INTO airfoil_loop_points(frame_id, quantity, sequence, alpha_deg, "
                     "value, sw_version,"
                     " written_at) VALUES (?,?,?,?,?,?,?)");
    const std::pair<const char*, const std::vector<aero::LoopPoint>*> loops[] = {
        {"cl", &f.cl}, {"cm", &f.cm}, {"cd", &f.cd}};
    for (const auto& [q, pts] : loops)
        for (size_t i = 0; i < pts->size(); ++i)
            pt.bindAll(id, q, static_cast<int>(i), (*pts)[i].alphaDeg, (*pts)[i].value, v, w).run();
    tx.commit();
    return id;
}

std::optional<AirfoilFrame> AirfoilRepository::frame(const std::string& name) {
    Statement st(c_,
                 "SELECT id, description, source, chord_m, mach, reduced_frequency, alpha_mean_deg,"
                 " alpha_amplitude_deg FROM airfoil_frames WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) return std::nullopt;
    AirfoilFrame f;
    f.name = name;
    const std::int64_t id = st.getInt(0);
    f.description = st.getText(1);
    f.source = st.getText(2);
    f.chord = st.getDouble(3);
    f.mach = st.getDouble(4);
    f.reducedFrequency = st.getDouble(5);
    f.alphaMeanDeg = st.getDouble(6);
    f.alphaAmplitudeDeg = st.getDouble(7);
    Statement pt(c_, "SELECT quantity, alpha_deg, value FROM airfoil_loop_points WHERE frame_id = ?"
                     " ORDER BY quantity, sequence");
    pt.bind(1, id);
    while (pt.step()) {
        const std::string q = pt.getText(0);
        auto& loop = q == "cl" ? f.cl : q == "cm" ? f.cm : f.cd;
        loop.push_back({pt.getDouble(1), pt.getDouble(2)});
    }
    return f;
}

std::vector<std::string> AirfoilRepository::frameNames() {
    Statement st(c_, "SELECT name FROM airfoil_frames ORDER BY name");
    std::vector<std::string> v;
    while (st.step()) v.push_back(st.getText(0));
    return v;
}

std::int64_t AirfoilRepository::insertCoefficients(const CoefficientSet& s) {
    if (s.name.empty()) throw InputError("coefficient set name", "", "must not be empty");
    if (s.model.empty())
        throw InputError("coefficient set '" + s.name + "' model", "", "must not be empty");
    if (!s.coefficients.isObject())
        throw InputError("coefficient set '" + s.name + "' coefficients", s.coefficients.dump(),
                         "must be a JSON object");
    Statement st(
        c_, "INSERT INTO coefficient_sets(name, model, series_id, coefficients_json, sw_version,"
            " written_at) VALUES (?,?,?,?,?,?)");
    st.bindAll(s.name, s.model, nullptr, s.coefficients.dump(), softwareVersion(), writeTime());
    st.bindId(3, s.seriesId);
    try {
        st.run();
    } catch (const DbError& e) {
        rethrowConstraint(e, "coefficient set name", s.name);
    }
    return c_.lastInsertId();
}

std::optional<CoefficientSet> AirfoilRepository::coefficients(const std::string& name) {
    Statement st(
        c_, "SELECT id, model, series_id, coefficients_json FROM coefficient_sets WHERE name = ?");
    st.bind(1, name);
    if (!st.step()) return std::nullopt;
    CoefficientSet s;
    s.id = st.getInt(0);
    s.name = name;
    s.model = st.getText(1);
    s.seriesId = st.getInt(2);
    s.coefficients = Json::parse(st.getText(3));
    return s;
}

}  // namespace flutter::db
