#pragma once
// The JSON a withdrawal or unlinking request travels as, from clicker admin
// or the dashboard to POST /api/researcher/withdraw and /unlink-ids: parsed
// here, once, with a sentence for each thing wrong, never an exception.
//   withdraw:   {"participant_id": UUID} or {"external_id": ID, "source": "prolific"},
//               optional "study", "reason"
//   unlink-ids: {"study": NAME, "before_us": INT or null, "force": BOOL}

#include "server/withdrawal/panel_id_unlinking.hpp"
#include "server/withdrawal/participant_erasure.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace clicker::withdrawal {

struct WithdrawalRequest {
    Target target;
    std::string reason = "at the participant's request";
};

[[nodiscard]] std::optional<WithdrawalRequest> parse_withdrawal(const nlohmann::json& body, std::string& problem);
[[nodiscard]] nlohmann::json to_json(const WithdrawalRequest& request);

// `unlinked_by` is not in the JSON: the server sets it from the sign-in.
[[nodiscard]] std::optional<UnlinkRequest> parse_unlink(const nlohmann::json& body, std::string& problem);
[[nodiscard]] nlohmann::json to_json(const UnlinkRequest& request);

// "2027-01-31" -> microseconds since the Unix epoch at that day's 00:00 UTC.
[[nodiscard]] std::optional<std::int64_t> parse_utc_date(const std::string& text);

} // namespace clicker::withdrawal
