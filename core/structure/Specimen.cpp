#include "core/structure/Specimen.h"

#include "core/common/Error.h"
#include "core/io/BundledResources.h"
#include "core/io/Csv.h"
#include "core/lab/FieldRules.h"
#include "core/laminate/Layup.h"

#include <cmath>
#include <cstdlib>

namespace flutter::structure {

std::string toString(SpecimenKind k) { return k == SpecimenKind::Wing ? "wing" : "plate"; }

SpecimenKind specimenKindFromString(const std::string& s) {
    if (s == "plate") return SpecimenKind::Plate;
    if (s == "wing") return SpecimenKind::Wing;
    throw InputError("kind", s, "must be 'plate' or 'wing'");
}

void Specimen::validate() const {
    lab::requireCode("specimen code", code);
    const std::string p = "specimen " + code + " ";
    if (layup.empty()) throw InputError(p + "layup", "", "must not be empty");
    lab::requireName(p + "layup", layup);
    int layupPlies = 0;
    try {
        layupPlies = laminate::parseLayup(layup).plies();
    } catch (const laminate::LayupParseError& e) {
        throw InputError(p + "layup", layup, e.rule());
    }
    requirePositive(p + "free length", freeLength);
    requirePositive(p + "chord", chord);
    if (plies < 0) throw InputError(p + "plies", std::to_string(plies), "must not be negative");
    if (plies != 0 && plies != layupPlies)
        throw InputError(p + "plies", std::to_string(plies),
                         "must equal the " + std::to_string(layupPlies) + " plies of layup " +
                             layup + " (or be 0, not stated)");
    if (measuredThickness) requirePositive(p + "measured thickness", *measuredThickness);
    if (measuredMass) requirePositive(p + "measured mass", *measuredMass);
    if (cubicTorsionStiffness) requireFinite(p + "K22^C", *cubicTorsionStiffness);
    if (hasFairing()) {
        if (fairing.rfind("NACA00", 0) != 0 || fairing.size() != 8)
            throw InputError(p + "fairing", fairing,
                             "must be 'none' or a symmetric NACA 00tt section");
        if (!(fairingStart >= 0.0 && fairingStart < 1.0))
            throw InputError(p + "fairing start", InputError::str(fairingStart),
                             "must lie in [0, 1)");
        if (!(thicknessRatio > 0.0 && thicknessRatio < 0.5))
            throw InputError(p + "thickness ratio", InputError::str(thicknessRatio),
                             "must lie in (0, 0.5)");
        if (fairingMaterial.empty())
            throw InputError(p + "fairing material", "", "must not be empty");
    }
    if (plyMaterial.empty()) throw InputError(p + "ply material", "", "must not be empty");
    lab::requireName(p + "ply material", plyMaterial);
    lab::requireName(p + "fairing", fairing, false);
    lab::requireName(p + "fairing material", fairingMaterial, false);
    requireFinite(p + "fairing start", fairingStart);
    requireFinite(p + "thickness ratio", thicknessRatio);
    lab::requireNotes(p + "K22^C provenance", cubicTorsionProvenance);
    lab::requireNotes(p + "notes", notes);
}

std::vector<Specimen> specimensFromCsv(const std::string& text) {
    csv::Table t = csv::parse(text);
    auto col = [&](const char* n) {
        int c = t.column(n);
        if (c < 0) throw InputError("specimens CSV header", n, "column is missing");
        return c;
    };
    const int cId = col("id"), cLay = col("layup"), cKind = col("kind"), cL = col("free_length_m"),
              cC = col("chord_m"), cP = col("plies"), cF = col("fairing"),
              cFs = col("fairing_start_fraction"), cN = col("notes");
    std::vector<Specimen> out;
    for (size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        const std::string where = "specimens CSV line " + std::to_string(t.rowLines[r]) + " ";
        if (row.size() != t.header.size())
            throw InputError(where + "fields", std::to_string(row.size()),
                             "must equal the header's " + std::to_string(t.header.size()));
        Specimen s;
        s.code = row[cId];
        s.layup = row[cLay];
        s.kind = specimenKindFromString(row[cKind]);
        s.freeLength = csv::toDouble(row[cL], where + "free_length_m");
        s.chord = csv::toDouble(row[cC], where + "chord_m");
        s.plies = static_cast<int>(csv::toDouble(row[cP], where + "plies"));
        s.fairing = row[cF].empty() ? "none" : row[cF];
        if (s.hasFairing()) {
            if (!row[cFs].empty())
                s.fairingStart = csv::toDouble(row[cFs], where + "fairing_start_fraction");
            if (s.fairing.size() == 8) s.thicknessRatio = std::atoi(s.fairing.c_str() + 6) / 100.0;
        }
        s.notes = row[cN];
        s.validate();
        out.push_back(s);
    }
    return out;
}

const std::vector<Specimen>& bundledSpecimens() {
    static const std::vector<Specimen> v = specimensFromCsv(bundled::specimensCsv());
    return v;
}

const Specimen& bundledSpecimen(const std::string& code) {
    for (const auto& s : bundledSpecimens())
        if (s.code == code) return s;
    throw InputError("specimen", code, "is not a bundled specimen code");
}

}  // namespace flutter::structure
