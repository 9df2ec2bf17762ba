#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flutter::structure {

enum class SpecimenKind { Plate, Wing };
std::string toString(SpecimenKind k);  // "plate" / "wing"
SpecimenKind specimenKindFromString(const std::string& s);

// A cantilevered test specimen as the lab describes it (SI inside: m, kg).
struct Specimen {
    std::string code;   // "P-0290", "W+1520", ...
    std::string layup;  // lab notation, e.g. "[0_2/90]s"
    SpecimenKind kind = SpecimenKind::Plate;
    double freeLength = 0;  // clamp to tip [m]
    double chord = 0;       // [m]
    int plies = 0;          // number of plies the layup should expand to (0 = unchecked)
    std::string plyMaterial = "AS4/3501-6 (flexural)";
    std::string fairing = "none";  // "none" or "NACA00tt"
    std::string fairingMaterial = "Styrofoam HD-300";
    double fairingStart = 1.0 / 6.0;              // fraction of span where the fairing begins
    double thicknessRatio = 0.0;                  // t/c of the fairing (0.12 for NACA0012)
    std::optional<double> measuredThickness;      // laminate thickness [m]
    std::optional<double> measuredMass;           // [kg]
    std::optional<double> cubicTorsionStiffness;  // fitted K22^C (2-13), generalised units
    std::string cubicTorsionProvenance;           // how K22^C was obtained
    // Ritz modes of the model K22^C was fitted in (K22^C acts on the 1st torsion coordinate of
    // that basis: the same wing gives about half the 5-mode value in 2 modes, docs/calibration.md
    // §7); none when it was given by hand, which any model may use.
    std::optional<int> cubicTorsionModes;
    std::string notes;

    bool hasFairing() const { return fairing != "none" && !fairing.empty(); }
    // The stored version this copy was read as (a database's row version; 0: not read from
    // one). An update of a version that is no longer the stored one is refused.
    std::int64_t rowVersion = 0;

    void validate() const;  // throws InputError naming the field, value and rule
};

// Parses the resources/specimens.csv format (id,layup,kind,free_length_m,chord_m,plies,
// fairing,fairing_start_fraction,notes). NACA00tt sets thicknessRatio = tt/100.
std::vector<Specimen> specimensFromCsv(const std::string& text);
// The specimens compiled in from resources/specimens.csv.
const std::vector<Specimen>& bundledSpecimens();
// Finds a bundled specimen by code; throws InputError if unknown.
const Specimen& bundledSpecimen(const std::string& code);

}  // namespace flutter::structure
