#pragma once
// Shared by the tests of the lab's records: refusals that name the field and the rule, and a
// run record that passes every rule.
#include "core/common/Error.h"
#include "core/common/Units.h"
#include "core/lab/RunRecords.h"

#include <gtest/gtest.h>
#include <string>

namespace flutter::labtest {

// Expects an InputError whose field and rule contain the given words.
template <class F> void expectRefused(F f, const std::string& field, const std::string& rule) {
    try {
        f();
        ADD_FAILURE() << "accepted; expected " << field << " / " << rule;
    } catch (const InputError& e) {
        EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
        EXPECT_NE(e.rule().find(rule), std::string::npos) << e.what();
    }
}

inline lab::WindTunnelRun goodRun() {
    lab::WindTunnelRun r;
    r.sequence = 1;
    r.startedAt = "2026-03-01T10:00:00Z";
    r.endedAt = "2026-03-01T10:01:30.5Z";
    r.status = lab::RunStatus::Complete;
    r.velocity = 20;
    r.rootAngle = units::degToRad(5);
    return r;
}

}  // namespace flutter::labtest
