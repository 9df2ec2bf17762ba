#pragma once
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace flutter::app {

// A subcommand handler gets its own argument list: element 0 is "flutterlab GROUP [NAME]"
// (for QCommandLineParser's messages), then the remaining arguments. It returns the exit code:
// 0 ok, 1 analysis did not converge or data invalid (message on stderr), 2 usage error.
using Handler = std::function<int(const QStringList& args)>;

struct CommandSpec {
    QString group;    // "analyze", "report", "db", ...
    QString name;     // "laminate" for `analyze laminate`; empty for a group-level command
    QString summary;  // one line for --help
    bool rendersPlots = false;  // needs a QApplication (offscreen platform when headless)
    Handler run;
};

// Another spelling of a subcommand, kept so that existing scripts keep working: `flutterlab
// GROUP ALIAS` runs `flutterlab GROUP CANONICAL` (docs/cli.md, "Aliases").
struct CommandAlias {
    const char* group;
    const char* alias;
    const char* canonical;
};
// The one table of aliases.
const std::vector<CommandAlias>& commandAliases();
// The aliases of a registered command (empty when it has none).
QStringList aliasesOf(const CommandSpec& spec);

class CommandRegistry {
public:
    static CommandRegistry& instance();
    void add(CommandSpec spec);
    // The command named `name` in `group`, an alias resolved to its canonical command.
    const CommandSpec* find(const QString& group, const QString& name) const;
    std::vector<const CommandSpec*> inGroup(const QString& group) const;
    const std::vector<CommandSpec>& all() const { return commands_; }

private:
    std::vector<CommandSpec> commands_;
};

// Static registration: `static RegisterCommand reg{{"analyze", "laminate", "...", false, &run}};`
struct RegisterCommand {
    explicit RegisterCommand(CommandSpec spec) { CommandRegistry::instance().add(std::move(spec)); }
};

// The top-level groups, in the order --help lists them.
struct GroupInfo {
    const char* name;
    const char* summary;
};
const std::vector<GroupInfo>& commandGroups();

}  // namespace flutter::app
