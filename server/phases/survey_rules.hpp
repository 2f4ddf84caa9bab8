#pragma once
// The survey's rules beyond an item's own values (docs/STUDY_FORMAT.md,
// "Survey"): show_if (an item asked only after certain earlier answers, e.g.
// no "why" after "No preference") and exclusive options ("None of these"
// stands alone). ("other" text sent without the "other" choice is dropped,
// not refused, by survey.cpp: the page never sends it, and an older page
// that did must not block a participant on a field they cannot see.) One place, shared by
// the study check, the submission and the simulated participant, so the three
// cannot disagree.

#include "server/study/checker.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <string>

namespace clicker::phases {

// Whether the page asks `item` given the answers so far (its show_if holds, or it has none).
[[nodiscard]] bool item_asked(const nlohmann::json& item, const nlohmann::json& answers);

// Checks an item's show_if against the earlier choice items' values on its page.
void check_show_if(study::Checker& c, const nlohmann::json& item, const std::string& path,
                   const std::map<std::string, std::set<std::string>>& earlier);

// The problem with a choice answer (an exclusive option chosen with others),
// in the study's wording; empty when none.
[[nodiscard]] std::string choice_rule_problem(const nlohmann::json& item, const nlohmann::json& clean,
                                              const study::Study& s);

// The error for an answer to an item the page did not ask (its show_if does not hold).
[[nodiscard]] std::string not_asked_problem(const study::Study& s);

// What the page leaves of a multiple choice after the participant ticks
// `chosen` in order: an exclusive option unticks the others and is unticked by them.
void keep_exclusive_alone(const nlohmann::json& item, nlohmann::json& chosen);

} // namespace clicker::phases
