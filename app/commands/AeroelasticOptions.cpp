#include "app/commands/AeroelasticOptions.h"

#include "app/CliOptions.h"
#include "app/SpecimenLookup.h"
#include "core/common/Error.h"
#include "core/common/Units.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <cstdio>

namespace flutter::app {

void addAeroelasticOptions(QCommandLineParser& p) {
    p.addOption({"specimen", "Specimen code, e.g. P-0290.", "CODE"});
    p.addOption({"db", "Lab database (default: the demo database, built on first use).", "FILE"});
    p.addOption({"modes", "Number of Ritz modes 1..5 (default 2: 1st bending, 1st torsion).", "N"});
    p.addOption({"gauss", "Gauss points per direction and span segment (default 12).", "N"});
    p.addOption({"curves",
                 "Static curve set: appendix-c-wing (default), naca0012-2d or a JSON file.",
                 "NAME"});
    p.addOption({"onera", "ONERA coefficient set: appendix-d (default) or a JSON file.", "NAME"});
    p.addOption({"no-spanwise-drop", "Turn off the spanwise lift drop 1.11(1 - xi^9) (C-2)."});
    p.addOption({"finite-span", "Turn on the finite-span angle reduction (C-3)."});
    p.addOption({"no-drag", "Leave the drag out of the modal forces."});
    p.addOption({"exact-angle", "Report tip twists as atan(dw/dy)."});
    p.addOption({"cubic", "Cubic torsional stiffening K22^C (2-13): the value stored with the "
                          "specimen (fitted by calibrate), or --k22c."});
    p.addOption({"k22c", "K22^C [N/m^3] to use with --cubic instead of the stored one.", "VALUE"});
    p.addOption({"rho", "Air density [kg/m^3] (default 1.226).", "RHO"});
    p.addOption({"mu", "Air viscosity [Pa s] (default 1.78e-5).", "MU"});
}

aeroelastic::AeroelasticModel aeroelasticModelFromOptions(const QCommandLineParser& p) {
    if (!p.isSet("specimen")) throw UsageError("--specimen is required");
    if (p.isSet("k22c") && !p.isSet("cubic")) throw UsageError("--k22c needs --cubic");
    const SpecimenSource src = lookupSpecimen(p.value("specimen"), p.value("db"));
    aeroelastic::AeroelasticConfig c;
    c.modes = optionalInt(p, "modes", c.modes);
    c.gaussPoints = optionalInt(p, "gauss", c.gaussPoints);
    if (p.isSet("curves")) c.curveSet = p.value("curves").toStdString();
    if (p.isSet("onera")) c.oneraSet = p.value("onera").toStdString();
    c.spanwiseLiftDrop = !p.isSet("no-spanwise-drop");
    c.finiteSpanReduction = p.isSet("finite-span");
    c.drag = !p.isSet("no-drag");
    c.exactAngle = p.isSet("exact-angle");
    c.cubicStiffening = p.isSet("cubic");
    if (p.isSet("k22c")) c.cubicTorsion = optionalDouble(p, "k22c", 0.0);
    c.airDensity = optionalDouble(p, "rho", c.airDensity);
    c.airViscosity = optionalDouble(p, "mu", c.airViscosity);
    return aeroelastic::AeroelasticModel(src.specimen, *src.materials, c);
}

void addHbOptions(QCommandLineParser& p) {
    p.addOption(
        {"harmonics", "Harmonics of the balance H = 1..7 (default 1; H > 1 needs --hb aft).", "H"});
    p.addOption({"hb",
                 "Harmonic-balance method: thesis (default: one harmonic, stall coefficients at "
                 "the cycle's mean) or aft (alternating frequency-time, instantaneous stall "
                 "coefficients as the time marching).",
                 "METHOD"});
    p.addOption({"hb-samples", "AFT samples per cycle (default: a power of two >= 8H).", "N"});
}

aeroelastic::HbSettings hbSettingsFromOptions(const QCommandLineParser& p) {
    aeroelastic::HbSettings s;
    s.harmonics = optionalInt(p, "harmonics", 1);
    if (p.isSet("hb")) s.method = aeroelastic::hbMethodFromName(p.value("hb").toStdString());
    s.samples = optionalInt(p, "hb-samples", 0);
    if (p.isSet("hb-samples") && s.isThesis())
        throw InputError("hb-samples", p.value("hb-samples").toStdString(),
                         "applies to --hb aft only");
    s.validate();
    return s;
}

QJsonObject hbSettingsJson(const aeroelastic::HbSettings& hb) {
    return QJsonObject{{"method", aeroelastic::hbMethodName(hb.method)},
                       {"harmonics", hb.harmonics},
                       {"samples", hb.isThesis() ? 0 : hb.sampleCount()}};
}

std::vector<double> anglesFromOption(const QCommandLineParser& p, const QString& option) {
    std::vector<double> v = parseRange(p.value(option), option);
    for (double& a : v) {
        if (!(std::abs(a) < 90))
            throw InputError(option.toStdString(), InputError::str(a),
                             "|root angle| must be < 90 deg");
        a = units::degToRad(a);
    }
    return v;
}

QJsonObject harmonicJson(const aeroelastic::Harmonic3& h) {
    return QJsonObject{{"mean", h.mean}, {"sin", h.sin}, {"cos", h.cos}};
}

QJsonObject harmonicJson(const aeroelastic::Harmonic3& h,
                         const std::vector<aeroelastic::SinCos>& harmonics) {
    QJsonObject o = harmonicJson(h);
    QJsonArray a;
    for (const auto& x : harmonics) a.append(QJsonObject{{"sin", x.sin}, {"cos", x.cos}});
    o["harmonics"] = a;
    return o;
}

QJsonObject lcoPointJson(const aeroelastic::LcoPoint& p) {
    QJsonObject o{{"velocity_mps", p.state.velocity},
                  {"root_angle_deg", units::radToDeg(p.state.rootAngle)},
                  {"frequency_hz", p.frequencyHz},
                  {"k", p.state.k},
                  {"tip_deflection_m", harmonicJson(p.tipDeflection, p.tipDeflectionHarmonics)},
                  {"tip_twist_rad", harmonicJson(p.tipTwist, p.tipTwistHarmonics)},
                  {"converged", p.status.converged},
                  {"iterations", p.status.iterations},
                  {"residual_norm", p.status.residualNorm},
                  {"reason", QString::fromStdString(p.status.reason)},
                  {"reason_code", reasonCode(p.status)},
                  {"far_branch", p.farBranch}};
    if (!p.note.empty()) o["note"] = QString::fromStdString(p.note);
    if (p.stable) o["stable"] = *p.stable;
    o["state"] =
        QJsonObject{{"q_mean", toJson(p.state.q.mean)}, {"q_sin", toJson(p.state.q.sin)},
                    {"q_cos", toJson(p.state.q.cos)},   {"k", p.state.k},
                    {"velocity_mps", p.state.velocity}, {"root_angle_rad", p.state.rootAngle}};
    if (p.state.higher.cols() > 0) {
        // Harmonics 2..H: per harmonic {"sin": [per mode], "cos": [per mode]}.
        QJsonArray hi;
        for (int c = 0; c + 1 < p.state.higher.cols(); c += 2)
            hi.append(QJsonObject{{"sin", toJson(Eigen::VectorXd(p.state.higher.col(c)))},
                                  {"cos", toJson(Eigen::VectorXd(p.state.higher.col(c + 1)))}});
        QJsonObject s = o["state"].toObject();
        s["q_higher"] = hi;
        o["state"] = s;
        o["tip_twist_peak_rad"] =
            QJsonObject{{"mean", p.tipTwistPeakMean}, {"amplitude", p.tipTwistPeakAmplitude}};
    }
    return o;
}

namespace {
Eigen::VectorXd vectorOf(const QJsonValue& v, int n, const char* key) {
    const QJsonArray a = v.toArray();
    if (a.size() != n)
        throw InputError(std::string("initial.state.") + key, std::to_string(a.size()) + " entries",
                         "must have one entry per mode (" + std::to_string(n) + ")");
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = a[i].toDouble();
    return x;
}
}  // namespace

aeroelastic::HarmonicState harmonicStateFromJsonFile(const QString& path, int modes) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw InputError("initial", path.toStdString(), "cannot be opened for reading");
    QJsonParseError err{};
    const QJsonDocument d = QJsonDocument::fromJson(f.readAll(), &err);
    if (d.isNull())
        throw InputError("initial", path.toStdString(),
                         "not JSON: " + err.errorString().toStdString());
    QJsonObject o = d.object();
    if (o.contains("points")) {
        const QJsonArray pts = o["points"].toArray();
        if (pts.isEmpty()) throw InputError("initial", path.toStdString(), "has no points");
        o = pts[0].toObject();
    }
    if (!o.contains("state"))
        throw InputError("initial", path.toStdString(),
                         "has no \"state\" (write it with analyze lco --json)");
    const QJsonObject s = o["state"].toObject();
    aeroelastic::HarmonicState h;
    h.q = {vectorOf(s["q_mean"], modes, "q_mean"), vectorOf(s["q_sin"], modes, "q_sin"),
           vectorOf(s["q_cos"], modes, "q_cos")};
    h.k = s["k"].toDouble();
    h.velocity = s["velocity_mps"].toDouble();
    h.rootAngle = s["root_angle_rad"].toDouble();
    const QJsonArray hi = s["q_higher"].toArray();
    h.higher = Eigen::MatrixXd::Zero(modes, 2 * hi.size());
    for (int j = 0; j < hi.size(); ++j) {
        const QJsonObject x = hi[j].toObject();
        h.higher.col(2 * j) = vectorOf(x["sin"], modes, "q_higher.sin");
        h.higher.col(2 * j + 1) = vectorOf(x["cos"], modes, "q_higher.cos");
    }
    requirePositive("initial.state.k", h.k);
    return h;
}

int convergenceExit(bool ok, const std::string& what, const std::string& reason) {
    if (ok) return 0;
    std::fprintf(stderr, "flutterlab: %s did not converge: %s\n", what.c_str(), reason.c_str());
    return 1;
}

}  // namespace flutter::app
