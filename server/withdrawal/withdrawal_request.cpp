#include "server/withdrawal/withdrawal_request.hpp"

#include <array>
#include <chrono>

namespace clicker::withdrawal {

namespace {

using nlohmann::json;

constexpr std::size_t max_id_length = 128;
constexpr std::array<const char*, 4> sources{"prolific", "panel", "mturk", "direct"};

// The string at `key` (absent: empty), or false with `problem` set.
bool text_field(const json& body, const char* key, std::size_t limit, std::string& out, std::string& problem)
{
    const auto it = body.find(key);
    if (it == body.end() || it->is_null()) {
        return true;
    }
    if (!it->is_string() || it->get_ref<const std::string&>().size() > limit) {
        problem = std::string("\"") + key + "\" must be text of at most " + std::to_string(limit) + " characters";
        return false;
    }
    out = it->get<std::string>();
    return true;
}

} // namespace

std::optional<WithdrawalRequest> parse_withdrawal(const json& body, std::string& problem)
{
    if (!body.is_object()) {
        problem = "send a JSON object";
        return std::nullopt;
    }
    WithdrawalRequest r;
    std::string reason;
    if (!text_field(body, "participant_id", max_id_length, r.target.participant_id, problem) ||
        !text_field(body, "external_id", max_id_length, r.target.external_id, problem) ||
        !text_field(body, "source", max_id_length, r.target.source, problem) ||
        !text_field(body, "study", max_id_length, r.target.study, problem) ||
        !text_field(body, "reason", max_reason_length, reason, problem)) {
        return std::nullopt;
    }
    if (r.target.participant_id.empty() == r.target.external_id.empty()) {
        problem = "name the participant by exactly one of \"participant_id\" and \"external_id\"";
        return std::nullopt;
    }
    if (r.target.source.empty()) {
        r.target.source = "prolific";
    }
    bool known = false;
    for (const char* s : sources) {
        known = known || r.target.source == s;
    }
    if (!known) {
        problem = "\"source\" is one of prolific, panel, mturk, direct";
        return std::nullopt;
    }
    if (!reason.empty()) {
        r.reason = reason;
    }
    return r;
}

json to_json(const WithdrawalRequest& r)
{
    json out{{"reason", r.reason}};
    if (!r.target.participant_id.empty()) {
        out["participant_id"] = r.target.participant_id;
    } else {
        out["external_id"] = r.target.external_id;
        out["source"] = r.target.source;
    }
    if (!r.target.study.empty()) {
        out["study"] = r.target.study;
    }
    return out;
}

std::optional<UnlinkRequest> parse_unlink(const json& body, std::string& problem)
{
    if (!body.is_object()) {
        problem = "send a JSON object";
        return std::nullopt;
    }
    UnlinkRequest r;
    if (!text_field(body, "study", max_id_length, r.study, problem)) {
        return std::nullopt;
    }
    if (r.study.empty()) {
        problem = "name the \"study\"";
        return std::nullopt;
    }
    if (const auto it = body.find("before_us"); it != body.end() && !it->is_null()) {
        if (!it->is_number_integer()) {
            problem = "\"before_us\" must be an integer (microseconds since the Unix epoch) or null";
            return std::nullopt;
        }
        r.before_us = it->get<std::int64_t>();
    }
    if (const auto it = body.find("force"); it != body.end()) {
        if (!it->is_boolean()) {
            problem = "\"force\" must be true or false";
            return std::nullopt;
        }
        r.force = it->get<bool>();
    }
    return r;
}

json to_json(const UnlinkRequest& r)
{
    return {{"study", r.study}, {"before_us", r.before_us ? json(*r.before_us) : json(nullptr)}, {"force", r.force}};
}

std::optional<std::int64_t> parse_utc_date(const std::string& text)
{
    if (text.size() != 10 || text[4] != '-' || text[7] != '-') {
        return std::nullopt;
    }
    int parts[3] = {0, 0, 0};
    const std::size_t starts[3] = {0, 5, 8};
    const std::size_t lengths[3] = {4, 2, 2};
    for (int i = 0; i < 3; ++i) {
        for (std::size_t k = 0; k < lengths[i]; ++k) {
            const char c = text[starts[i] + k];
            if (c < '0' || c > '9') {
                return std::nullopt;
            }
            parts[i] = parts[i] * 10 + (c - '0');
        }
    }
    using namespace std::chrono;
    const year_month_day day{year{parts[0]}, month{static_cast<unsigned>(parts[1])}, std::chrono::day{static_cast<unsigned>(parts[2])}};
    if (!day.ok()) {
        return std::nullopt;
    }
    return duration_cast<microseconds>(sys_days{day}.time_since_epoch()).count();
}

} // namespace clicker::withdrawal
