#pragma once
// The study's bonus rules (study.json "bonuses") evaluated over a
// participant's stored block summaries, at completion. A pure function: the
// flow engine stores what it returns (participant_rows.hpp, bonuses).

#include "server/flow/participant_rows.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <vector>

namespace clicker::flow {

// One entry per rule, in the study's order. A rule's value aggregates the
// metric over the phases of its type that stored a numeric summary value;
// with none, the value is empty and the rule is not met.
[[nodiscard]] std::vector<rows::Bonus> evaluate_bonuses(const std::vector<study::BonusRule>& rules,
                                                        const Participant::Phases& phases,
                                                        const std::map<int, SummaryNumbers>& summaries);

} // namespace clicker::flow
