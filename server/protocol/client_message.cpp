#include "server/protocol/client_message.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace clicker::protocol {

namespace {

using nlohmann::json;

// Sequence numbers and step indexes are counters: non-negative and well
// inside what JavaScript numbers represent exactly.
constexpr std::int64_t max_counter = (std::int64_t{1} << 53) - 1;

bool read_counter(const json& obj, const char* key, std::int64_t& out, std::string& error)
{
    const auto it = obj.find(key);
    if (it == obj.end() || !it->is_number_integer()) {
        error = std::string("'") + key + "' must be a whole number";
        return false;
    }
    if (it->is_number_unsigned() ? it->get<std::uint64_t>() > static_cast<std::uint64_t>(max_counter)
                                 : (it->get<std::int64_t>() < 0 || it->get<std::int64_t>() > max_counter)) {
        error = std::string("'") + key + "' is out of range";
        return false;
    }
    out = it->get<std::int64_t>();
    return true;
}

bool read_time(const json& obj, const char* key, double& out, std::string& error)
{
    const auto t = obj.find(key);
    if (t == obj.end() || !t->is_number() || !std::isfinite(t->get<double>()) || t->get<double>() < 0.0) {
        error = std::string("'") + key + "' must be the page's performance.now() in milliseconds";
        return false;
    }
    out = t->get<double>();
    return true;
}

bool read_input(const json& obj, InputDevice& out, std::string& error)
{
    const auto input = obj.find("input");
    const std::string* device = input != obj.end() && input->is_string() ? &input->get_ref<const std::string&>() : nullptr;
    if (device && *device == "button") {
        out = InputDevice::button;
    } else if (device && *device == "key") {
        out = InputDevice::key;
    } else {
        error = "'input' must be \"button\" or \"key\"";
        return false;
    }
    return true;
}

ClientMessage parse_feedback(const json& obj)
{
    FeedbackMessage m;
    std::string error;
    if (!read_counter(obj, "seq", m.seq, error) || !read_counter(obj, "step", m.step, error)) {
        return ParseError{error};
    }
    const auto value = obj.find("value");
    if (value == obj.end() || !value->is_number_integer() ||
        (value->get<std::int64_t>() != 1 && value->get<std::int64_t>() != -1)) {
        return ParseError{"'value' must be 1 (reward) or -1 (punish)"};
    }
    m.value = static_cast<int>(value->get<std::int64_t>());
    if (!read_input(obj, m.input, error) || !read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_suggest(const json& obj)
{
    SuggestMessage m;
    std::string error;
    if (!read_counter(obj, "seq", m.seq, error) || !read_counter(obj, "step", m.step, error)) {
        return ParseError{error};
    }
    const auto action = obj.find("action");
    if (action == obj.end() || !action->is_string() || action->get_ref<const std::string&>().size() > 16) {
        return ParseError{"'action' must be the name of a direction, e.g. \"north\""};
    }
    m.action = action->get<std::string>();
    if (!read_input(obj, m.input, error) || !read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_finish(const json& obj)
{
    FinishMessage m;
    std::string error;
    if (!read_counter(obj, "seq", m.seq, error) || !read_counter(obj, "step", m.step, error) ||
        !read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_rendered(const json& obj)
{
    RenderedMessage m;
    std::string error;
    if (!read_counter(obj, "step", m.step, error) || !read_time(obj, "t", m.frame_time_ms, error) ||
        !read_time(obj, "drawn", m.drawn_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_pong(const json& obj)
{
    PongMessage m;
    std::string error;
    if (!read_counter(obj, "id", m.id, error) || !read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_pause(const json& obj)
{
    PauseMessage m;
    std::string error;
    const auto reason = obj.find("reason");
    static constexpr std::array<std::pair<std::string_view, PauseReason>, 4> reasons{
        {{"hidden", PauseReason::hidden}, {"blur", PauseReason::blur}, {"focus", PauseReason::focus},
         {"confirm", PauseReason::confirm}}};
    const auto known = reason != obj.end() && reason->is_string()
                           ? std::find_if(reasons.begin(), reasons.end(),
                                          [&](const auto& r) { return r.first == reason->get_ref<const std::string&>(); })
                           : reasons.end();
    if (known == reasons.end()) {
        return ParseError{"'reason' must be \"hidden\", \"blur\", \"focus\" or \"confirm\""};
    }
    m.reason = known->second;
    if (!read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

ClientMessage parse_resume(const json& obj)
{
    ResumeMessage m;
    std::string error;
    if (!read_time(obj, "t", m.client_time_ms, error)) {
        return ParseError{error};
    }
    return m;
}

} // namespace

std::string_view to_string(PauseReason r)
{
    switch (r) {
    case PauseReason::hidden: return "hidden";
    case PauseReason::blur: return "blur";
    case PauseReason::focus: return "focus";
    case PauseReason::confirm: return "confirm";
    }
    return "hidden";
}

std::string_view to_string(InputDevice d) { return d == InputDevice::key ? "key" : "button"; }

ClientMessage parse_client_message(std::string_view text)
{
    // parse(..., nullptr, false): no exceptions, a discarded value on bad JSON.
    const json doc = json::parse(text.begin(), text.end(), nullptr, false);
    if (doc.is_discarded()) {
        return ParseError{"the message is not valid JSON"};
    }
    if (!doc.is_object()) {
        return ParseError{"a message must be a JSON object"};
    }
    const auto v = doc.find("v");
    if (v == doc.end() || !v->is_number_integer() || v->get<std::int64_t>() != version) {
        return ParseError{"unsupported protocol version (this server speaks v" + std::to_string(version) + ")"};
    }
    const auto type = doc.find("type");
    if (type == doc.end() || !type->is_string()) {
        return ParseError{"'type' must be a string"};
    }
    const auto& name = type->get_ref<const std::string&>();
    if (name == "feedback") {
        return parse_feedback(doc);
    }
    if (name == "suggest") {
        return parse_suggest(doc);
    }
    if (name == "rendered") {
        return parse_rendered(doc);
    }
    if (name == "pong") {
        return parse_pong(doc);
    }
    if (name == "pause") {
        return parse_pause(doc);
    }
    if (name == "resume") {
        return parse_resume(doc);
    }
    if (name == "finish") {
        return parse_finish(doc);
    }
    return ParseError{"unknown message type"};
}

} // namespace clicker::protocol
