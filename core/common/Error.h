#pragma once
#include <sstream>
#include <stdexcept>
#include <string>

namespace flutter {

// Bad input: names the field, the offending value and the rule it breaks.
// Every validation in core/, db/ and app/ throws this (or a subclass) so that the CLI can
// map it to exit code 1 and the GUI can show the message next to the field.
class InputError : public std::invalid_argument {
public:
    InputError(std::string field, std::string value, std::string rule)
        : std::invalid_argument(compose(field, value, rule)), field_(std::move(field)),
          value_(std::move(value)), rule_(std::move(rule)) {}

    const std::string& field() const { return field_; }
    const std::string& value() const { return value_; }
    const std::string& rule() const { return rule_; }

    template <class T> static std::string str(const T& v) {
        std::ostringstream os;
        os.precision(12);
        os << v;
        return os.str();
    }

private:
    static std::string compose(const std::string& f, const std::string& v, const std::string& r);
    std::string field_, value_, rule_;
};

// The value as an error message shows it: control
// bytes and bytes that are not UTF-8 as \xNN (a NUL would end what() there), and a long value
// cut after kShownValueBytes with the length it has. value() keeps the bytes as given.
std::string printableValue(const std::string& value);
constexpr std::size_t kShownValueBytes = 160;

// Throws InputError unless value > 0 and finite.
void requirePositive(const std::string& field, double value);
// Throws InputError unless value is finite.
void requireFinite(const std::string& field, double value);

}  // namespace flutter
