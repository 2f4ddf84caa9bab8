#include "server/flow/participant.hpp"

namespace clicker::flow {

std::string_view to_string(Status status)
{
    switch (status) {
    case Status::started: return "started";
    case Status::active: return "active";
    case Status::completed: return "completed";
    case Status::screened_out: return "screened_out";
    case Status::excluded: return "excluded";
    case Status::declined: return "declined";
    case Status::abandoned: return "abandoned";
    }
    return "started";
}

std::optional<Status> parse_status(std::string_view text)
{
    for (const auto s : {Status::started, Status::active, Status::completed, Status::screened_out, Status::excluded,
                         Status::declined, Status::abandoned}) {
        if (text == to_string(s)) {
            return s;
        }
    }
    return std::nullopt;
}

SummaryNumbers summary_numbers_of(const nlohmann::json& result)
{
    SummaryNumbers out;
    if (!result.is_object()) {
        return out;
    }
    const auto summary = result.find("summary");
    if (summary == result.end() || !summary->is_object()) {
        return out;
    }
    for (const auto& [name, value] : summary->items()) {
        if (value.is_number()) {
            out.emplace(name, value.get<double>());
        }
    }
    return out;
}

} // namespace clicker::flow
