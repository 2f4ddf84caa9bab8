#include "server/study/substitution.hpp"

namespace clicker::study {

namespace {

using nlohmann::json;

const json* lookup(const Scope& scope, const std::string& ref)
{
    const auto dot = ref.find('.');
    if (dot == std::string::npos) {
        return nullptr;
    }
    const auto it = scope.find(ref.substr(0, dot));
    if (it == scope.end() || !it->second.is_object()) {
        return nullptr;
    }
    const auto v = it->second.find(ref.substr(dot + 1));
    return v == it->second.end() ? nullptr : &*v;
}

bool is_reference_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
}

json substitute_string(const std::string& s, const Scope& scope, const std::string& path, std::vector<StudyError>& errors)
{
    if (s.size() > 1 && s[0] == '$' && s[1] != '{') {
        const std::string ref = s.substr(1);
        bool plain = true;
        for (const char c : ref) {
            plain = plain && is_reference_char(c);
        }
        if (plain && ref.find('.') != std::string::npos) {
            if (const json* v = lookup(scope, ref)) {
                return *v;
            }
            errors.push_back({path, "unknown reference '" + s + "'"});
            return s;
        }
    }
    std::string out;
    std::size_t i = 0;
    while (i < s.size()) {
        const auto open = s.find("${", i);
        if (open == std::string::npos) {
            out += s.substr(i);
            break;
        }
        const auto close = s.find('}', open);
        if (close == std::string::npos) {
            out += s.substr(i);
            break;
        }
        out += s.substr(i, open - i);
        const std::string ref = s.substr(open + 2, close - open - 2);
        const json* v = lookup(scope, ref);
        if (v && v->is_string()) {
            out += v->get<std::string>();
        } else if (v && v->is_number()) {
            out += v->dump();
        } else {
            errors.push_back({path, "unknown reference '${" + ref + "}' (or its value is not text or a number)"});
            out += s.substr(open, close - open + 1);
        }
        i = close + 1;
    }
    return out;
}

} // namespace

json substitute(const json& value, const Scope& scope, const std::string& path, std::vector<StudyError>& errors)
{
    if (value.is_string()) {
        return substitute_string(value.get<std::string>(), scope, path, errors);
    }
    if (value.is_array()) {
        json out = json::array();
        for (std::size_t i = 0; i < value.size(); ++i) {
            out.push_back(substitute(value[i], scope, path + "/" + std::to_string(i), errors));
        }
        return out;
    }
    if (!value.is_object()) {
        return value;
    }
    if (const auto sel = value.find("$select"); sel != value.end()) {
        const json* key = sel->is_string() ? lookup(scope, sel->get<std::string>()) : nullptr;
        if (!key) {
            errors.push_back({path + "/$select", "expected a reference such as \"condition.speed\" that exists"});
            return value;
        }
        const std::string name = key->is_string() ? key->get<std::string>() : key->dump();
        const auto cases = value.find("cases");
        if (cases != value.end() && cases->is_object() && cases->contains(name)) {
            return substitute((*cases)[name], scope, path + "/cases/" + name, errors);
        }
        if (const auto d = value.find("default"); d != value.end()) {
            return substitute(*d, scope, path + "/default", errors);
        }
        errors.push_back({path + "/cases", "no case for '" + name + "' and no default"});
        return value;
    }
    json out = json::object();
    for (const auto& [k, v] : value.items()) {
        out[k] = substitute(v, scope, path + "/" + k, errors);
    }
    return out;
}

} // namespace clicker::study
