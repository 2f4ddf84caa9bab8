#include "server/cli/command_line.hpp"

#include <algorithm>
#include <sstream>

namespace clicker::cli {

std::optional<std::string> ParsedArgs::get(const std::string& name) const
{
    auto it = values_.find(name);
    if (it == values_.end() || it->second.empty()) {
        return std::nullopt;
    }
    return it->second.back();
}

std::string ParsedArgs::get_or(const std::string& name, const std::string& fallback) const
{
    return get(name).value_or(fallback);
}

std::vector<std::string> ParsedArgs::all(const std::string& name) const
{
    auto it = values_.find(name);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
}

struct Parser {
    static ParseResult run(const CommandSpec& spec, const std::vector<std::string>& argv)
    {
        ParseResult result;
        ParsedArgs args;
        for (std::size_t i = 0; i < argv.size(); ++i) {
            const std::string& word = argv[i];
            if (word == "--help" || word == "-h") {
                result.help_requested = true;
                return result;
            }
            if (word.rfind("--", 0) != 0) {
                if (spec.positional_name.empty()) {
                    result.error = "unexpected argument '" + word + "'";
                    return result;
                }
                args.positionals_.push_back(word);
                continue;
            }
            std::string name = word.substr(2);
            std::optional<std::string> inline_value;
            if (auto eq = name.find('='); eq != std::string::npos) {
                inline_value = name.substr(eq + 1);
                name = name.substr(0, eq);
            }
            auto opt = std::find_if(spec.options.begin(), spec.options.end(),
                                    [&](const OptionSpec& o) { return o.name == name; });
            if (opt == spec.options.end()) {
                result.error = "unknown option '--" + name + "' (see 'clicker " + spec.name + " --help')";
                return result;
            }
            if (!opt->repeatable && args.values_.count(name) > 0) {
                result.error = "option '--" + name + "' given twice";
                return result;
            }
            if (opt->value_name.empty()) {
                if (inline_value) {
                    result.error = "option '--" + name + "' takes no value";
                    return result;
                }
                args.values_[name].push_back("true");
                continue;
            }
            if (!inline_value) {
                if (i + 1 >= argv.size()) {
                    result.error = "option '--" + name + "' needs a value " + opt->value_name;
                    return result;
                }
                inline_value = argv[++i];
            }
            args.values_[name].push_back(*inline_value);
        }
        result.args = std::move(args);
        return result;
    }
};

ParseResult parse(const CommandSpec& spec, const std::vector<std::string>& argv)
{
    return Parser::run(spec, argv);
}

std::string help_text(const CommandSpec& spec)
{
    std::ostringstream out;
    out << "usage: clicker " << spec.name << " [options]";
    if (!spec.positional_name.empty()) {
        out << " " << spec.positional_name;
    }
    out << "\n\n" << spec.summary << "\n";
    if (!spec.positional_name.empty()) {
        out << "\n  " << spec.positional_name << "\n      " << spec.positional_help << "\n";
    }
    out << "\noptions:\n";
    for (const auto& o : spec.options) {
        std::string left = "--" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
        out << "  " << left << "\n      " << o.help << "\n";
    }
    out << "  --help\n      show this help\n";
    return out.str();
}

} // namespace clicker::cli
