// flutterlab analyze fourier --curve NAME --alpha0-deg A --alphav-deg B
// Harmonics of the stall deviation ΔC(α0 + α_v sin φ) (model.md §7; docs/cli/aero.md).
#include "app/CliOptions.h"
#include "app/CommandRegistry.h"

#include "core/aero/AeroSetJson.h"
#include "core/aero/StallFourier.h"
#include "core/common/Units.h"

#include <QCommandLineParser>
#include <QTextStream>

namespace flutter::app {
namespace {

QJsonObject harmonicsJson(const aero::PhaseHarmonics& h) {
    return QJsonObject{{"mean", h.mean}, {"first", h.first}, {"second", h.second}};
}

int runFourier(const QStringList& args) {
    QCommandLineParser p;
    p.addOption({"curve", "Static curve set: a built-in name or a JSON file.", "NAME|FILE.json",
                 "appendix-c-wing"});
    p.addOption({"alpha0-deg", "Mean angle of attack [deg].", "A"});
    p.addOption({"alphav-deg", "Amplitude [deg] (>= 0).", "B"});
    if (!parseArgs(
            p, args,
            "Fourier harmonics of the stall deviation for alpha = alpha0 + alphav sin(phi)."))
        return 0;
    const double a0 = requireDouble(p, "alpha0-deg"), av = requireDouble(p, "alphav-deg");
    const auto curves = aero::resolveCurveSet(p.value("curve").toStdString());
    const double a0r = units::degToRad(a0), avr = units::degToRad(av);
    const auto L = aero::phaseHarmonics(aero::stallPieces(curves.lift), a0r, avr);
    const auto M = aero::phaseHarmonics(aero::stallPieces(curves.moment), a0r, avr);
    const auto D = aero::phaseHarmonics(aero::dragPieces(curves.drag), a0r, avr);
    if (p.isSet("json")) {
        printJson(QJsonObject{{"curve", QString::fromStdString(curves.name)},
                              {"alpha0_deg", a0},
                              {"alphav_deg", av},
                              {"lift_deviation", harmonicsJson(L)},
                              {"moment_deviation", harmonicsJson(M)},
                              {"profile_drag", harmonicsJson(D)}});
    } else {
        QTextStream s(stdout);
        s << "dCL: mean " << L.mean << "  first (sin phi) " << L.first << "  second (cos 2phi) "
          << L.second << "\n"
          << "dCM: mean " << M.mean << "  first " << M.first << "  second " << M.second << "\n"
          << "CD0: mean " << D.mean << "  first " << D.first << "  second " << D.second << "\n";
    }
    return 0;
}

RegisterCommand reg{{"analyze", "fourier", "Fourier harmonics of a static curve's stall deviation",
                     false, &runFourier}};

}  // namespace
}  // namespace flutter::app
