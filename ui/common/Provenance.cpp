#include "ui/common/Provenance.h"

namespace flutter::ui {

QStringList provenanceBadges(const structure::Specimen& s, const laminate::MaterialLibrary& lib) {
    QStringList badges;
    const auto badge = [&](const std::string& name, const laminate::MaterialStatus* status) {
        if (name.empty()) return;
        const auto st = status ? *status : laminate::MaterialStatus::Assumed;
        if (st != laminate::MaterialStatus::Measured)
            badges << QString::fromStdString(laminate::toString(st) + " material: " + name);
    };
    const auto* ply = lib.findPly(s.plyMaterial);
    badge(s.plyMaterial, ply ? &ply->status : nullptr);
    if (s.hasFairing()) {
        const auto* fairing = lib.findIsotropic(s.fairingMaterial);
        badge(s.fairingMaterial, fairing ? &fairing->status : nullptr);
    }
    return badges;
}

}  // namespace flutter::ui
