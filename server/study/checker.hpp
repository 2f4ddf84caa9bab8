#pragma once
// Collects StudyErrors while reading study.json: typed field access that
// names the JSON pointer of anything missing or of the wrong type. It also
// remembers which keys of each object were looked up, so every key nothing
// looked up is reported as unknown (a typo: "titel", "prolifc") without a
// list of allowed keys per object beside the code that reads them.

#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <map>
#include <set>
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
        looked_up(obj, path, key);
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

    // Keys of `obj` (at `path`) that code other than the checker reads (the
    // flow engine, the pages), so they are not unknown.
    void known(const nlohmann::json& obj, const std::string& path, std::initializer_list<const char*> keys)
    {
        for (const char* key : keys) {
            looked_up(obj, path, key);
        }
    }

    // Takes over what another checker looked up (the per-cell phase checks).
    void merge_keys(const Checker& other)
    {
        for (const auto& [path, keys] : other.keys_) {
            auto& mine = keys_[path];
            mine.present.insert(keys.present.begin(), keys.present.end());
            mine.looked_up.insert(keys.looked_up.begin(), keys.looked_up.end());
        }
    }

    // One error per key of a looked-into object that was never looked up.
    [[nodiscard]] std::vector<StudyError> unknown_keys() const;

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

private:
    struct Keys {
        std::set<std::string> present; // the object's keys
        std::set<std::string> looked_up;
    };

    void looked_up(const nlohmann::json& obj, const std::string& path, const std::string& key)
    {
        auto& keys = keys_[path];
        if (obj.is_object()) {
            // Resolved per cell, one path may hold different keys ($select cases).
            for (const auto& [k, v] : obj.items()) {
                keys.present.insert(k);
            }
        }
        keys.looked_up.insert(key);
    }

    std::map<std::string, Keys> keys_; // by the object's JSON pointer
};

} // namespace clicker::study
