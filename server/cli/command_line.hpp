#pragma once
// A small, strict parser for `clicker SUBCOMMAND [--option VALUE]...`.
// Unknown options, missing values and repeated options are errors, so a typo
// never silently falls back to a default.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clicker::cli {

struct OptionSpec {
    std::string name;       // without the leading "--"
    std::string value_name; // empty for a flag that takes no value
    std::string help;
    bool repeatable = false; // values collect in order
};

struct CommandSpec {
    std::string name;
    std::string summary;
    std::vector<OptionSpec> options;
    std::string positional_name; // empty: no positional arguments allowed
    std::string positional_help;
};

class ParsedArgs {
public:
    [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) > 0; }
    [[nodiscard]] std::optional<std::string> get(const std::string& name) const;
    [[nodiscard]] std::string get_or(const std::string& name, const std::string& fallback) const;
    [[nodiscard]] std::vector<std::string> all(const std::string& name) const;
    [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }

private:
    friend struct Parser;
    std::map<std::string, std::vector<std::string>> values_;
    std::vector<std::string> positionals_;
};

// The outcome of parsing: either arguments, a request for help, or an error
// sentence for the user (one line).
struct ParseResult {
    std::optional<ParsedArgs> args;
    bool help_requested = false;
    std::string error;
};

[[nodiscard]] ParseResult parse(const CommandSpec& spec, const std::vector<std::string>& argv);

// The help text of a subcommand: usage line, summary and every option.
[[nodiscard]] std::string help_text(const CommandSpec& spec);

} // namespace clicker::cli
