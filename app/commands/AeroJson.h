#pragma once
// The loop error's JSON, shared by `analyze loop` and `identify onera` (docs/cli/aero.md): core
// JSON, as `identify onera` writes its set file with it (print it with toQtJson).
#include "core/aero/LoopError.h"
#include "core/io/Json.h"

namespace flutter::app {

// {"rms", "max", "points"} of one coefficient.
inline Json statsJson(const aero::ErrorStats& s) {
    Json v = Json(Json::Object{});
    v["rms"] = s.rms;
    v["max"] = s.max;
    v["points"] = s.points;
    return v;
}

// {"cl": stats, "cm": stats}.
inline Json errorJson(const aero::LoopError& e) {
    Json v = Json(Json::Object{});
    v["cl"] = statsJson(e.cl);
    v["cm"] = statsJson(e.cm);
    return v;
}

}  // namespace flutter::app
