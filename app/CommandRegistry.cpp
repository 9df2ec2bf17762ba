#include "app/CommandRegistry.h"

namespace flutter::app {

CommandRegistry& CommandRegistry::instance() {
    static CommandRegistry r;
    return r;
}

void CommandRegistry::add(CommandSpec spec) { commands_.push_back(std::move(spec)); }

const CommandSpec* CommandRegistry::find(const QString& group, const QString& name) const {
    for (const auto& c : commands_)
        if (c.group == group && c.name == name) return &c;
    for (const auto& a : commandAliases())
        if (group == a.group && name == a.alias) return find(group, a.canonical);
    return nullptr;
}

std::vector<const CommandSpec*> CommandRegistry::inGroup(const QString& group) const {
    std::vector<const CommandSpec*> out;
    for (const auto& c : commands_)
        if (c.group == group) out.push_back(&c);
    return out;
}

const std::vector<CommandAlias>& commandAliases() {
    // The static-points and runs CSVs (docs/database.md) were importable under two names each:
    // one command each now, the other name an alias.
    static const std::vector<CommandAlias> a = {
        {"import", "static-points", "static"},
        {"import", "run", "runs"},
    };
    return a;
}

QStringList aliasesOf(const CommandSpec& spec) {
    QStringList out;
    for (const auto& a : commandAliases())
        if (spec.group == a.group && spec.name == a.canonical) out << a.alias;
    return out;
}

const std::vector<GroupInfo>& commandGroups() {
    static const std::vector<GroupInfo> g = {
        {"analyze", "run an analysis (laminate, modes, static, loop, ug, lco, ...)"},
        {"identify", "identify model coefficients from measured data"},
        {"import", "import CSV data into a database"},
        {"calibrate", "fit a strain-gauge calibration from a static test"},
        {"simulate", "generate simulated tests with the model (flagged as simulated)"},
        {"acquire", "record a run from an instrument (libsigrok) or the simulated rig"},
        {"report", "write a correlation report (pdf, html, csv)"},
        {"demo", "build the demo database and write its outputs"},
        {"db", "check, migrate or export a database"},
    };
    return g;
}

}  // namespace flutter::app
