#pragma once
// Collects StudyErrors while reading study.json: typed field access that
// names the JSON pointer of anything missing or of the wrong type.

#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace clicker::study {

enum class Kind { string, integer, number, boolean, object, array };

class Checker {
public:
    std::vector<StudyError> errors;

    void fail(std::string path, std::string message) { errors.push_back({std::move(path), std::move(message)}); }

    // obj[key] when present with the right kind; otherwise records an error
    // (unless optional and absent) and returns nullptr.
    const nlohmann::json* field(const nlohmann::json& obj, const std::string& path, const std::string& key, Kind kind,
                                const std::string& expected, bool required = true)
    {
        const std::string here = path + "/" + key;
        const auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) {
                fail(here, "missing; expected " + expected);
            }
            return nullptr;
        }
        if (!is(*it, kind)) {
            fail(here, "expected " + expected);
            return nullptr;
        }
        return &*it;
    }

    std::string string_or(const nlohmann::json& obj, const std::string& path, const std::string& key,
                          const std::string& expected, const std::string& fallback, bool required = false)
    {
        const auto* v = field(obj, path, key, Kind::string, expected, required);
        return v ? v->get<std::string>() : fallback;
    }

    static bool is(const nlohmann::json& v, Kind kind)
    {
        switch (kind) {
        case Kind::string: return v.is_string();
        case Kind::integer: return v.is_number_integer();
        case Kind::number: return v.is_number();
        case Kind::boolean: return v.is_boolean();
        case Kind::object: return v.is_object();
        case Kind::array: return v.is_array();
        }
        return false;
    }
};

} // namespace clicker::study
