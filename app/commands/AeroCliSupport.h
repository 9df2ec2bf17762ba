#pragma once
// Shared pieces of the aero commands (analyze loop, analyze fourier, identify onera).
#include "core/aero/LoopError.h"
#include "core/io/Json.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QStringList>

namespace flutter::app::aerocli {

// core JSON → Qt JSON (for printJson).
inline QJsonObject toQt(const Json& v) {
    return QJsonDocument::fromJson(QByteArray::fromStdString(v.dump())).object();
}

inline Json statsJson(const aero::ErrorStats& s) {
    Json v = Json(Json::Object{});
    v["rms"] = s.rms;
    v["max"] = s.max;
    v["points"] = s.points;
    return v;
}

inline Json errorJson(const aero::LoopError& e) {
    Json v = Json(Json::Object{});
    v["cl"] = statsJson(e.cl);
    v["cm"] = statsJson(e.cm);
    return v;
}

// `--frames A B C --static D E` → `--frames A --frames B --frames C --static D --static E`,
// so that QCommandLineParser sees one value per occurrence of a multi-valued option.
inline QStringList expandMultiValued(const QStringList& args, const QStringList& multi) {
    QStringList out;
    QString current;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (i > 0 && a.startsWith("--")) {
            const QString name = a.mid(2).section('=', 0, 0);
            current = multi.contains(name) && !a.contains('=') ? name : QString();
            out << a;
            if (!current.isEmpty() && i + 1 < args.size() && !args[i + 1].startsWith("--"))
                out << args[++i];
            continue;
        }
        if (!current.isEmpty() && i > 0) {
            out << ("--" + current) << a;
            continue;
        }
        out << a;
    }
    return out;
}

}  // namespace flutter::app::aerocli
