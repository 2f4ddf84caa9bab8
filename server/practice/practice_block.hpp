#pragma once
// The `block` of a practice phase (docs/STUDY_FORMAT.md, "Practice phases"),
// parsed from the study's untrusted JSON into plain values. Raza et al.
// (shared/seeds/002, section 7.3) practise single-box Sokoban two ways:
//   practice_control   the participant moves the agent; passes after `wins`
//                      wins and `losses` losses (the paper: 2 and 2)
//   practice_feedback  a seeded sequence of `sequence_length` state-action
//                      pairs, cycled; passes after `required_streak`
//                      consecutive correct answers (the paper: 50 and 7)
// Parsing never throws: every problem is a StudyError with its JSON path.

#include "learner/sokoban/layout.hpp"
#include "server/study/study_error.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::practice {

enum class PracticeKind { control, feedback };
// SfRA: reward/punish the action shown; SfAA: suggest the action (arrows).
enum class PracticeMethod { sfra, sfaa };

struct PracticeBlock {
    PracticeKind kind = PracticeKind::control;
    learner::sokoban::Layout layout; // `map`, or the Raza layout
    // practice_control
    int wins = 2;
    int losses = 2;
    // practice_feedback
    PracticeMethod method = PracticeMethod::sfra;
    int required_streak = 7;
    std::size_t sequence_length = 50;
    // Fixed: every participant sees the same sequence (the paper's "to make
    // the practice phase consistent for every user"); absent: the phase seed.
    std::optional<std::uint64_t> sequence_seed;
    // Text files of the study folder, shown by the page.
    std::string passed_text;
    std::string retry_text; // feedback only: after a wrong answer
    nlohmann::json labels = nlohmann::json::object(); // page words, strings only
    nlohmann::json keys = nlohmann::json::object();   // sfra: {"reward", "punish"} KeyboardEvent.key, lower case
};

struct PracticeBlockParse {
    std::optional<PracticeBlock> block;
    std::vector<study::StudyError> errors;
};

[[nodiscard]] bool is_practice_phase_type(std::string_view phase_type);
[[nodiscard]] std::optional<PracticeKind> practice_kind(std::string_view phase_type);
[[nodiscard]] std::string_view method_name(PracticeMethod method);

// `json_path` prefixes every error's path (e.g. "/phases/3/block").
[[nodiscard]] PracticeBlockParse parse_practice_block(PracticeKind kind, const nlohmann::json& block,
                                                      const std::string& json_path);

// The words a practice block's "labels" may set: the practice page's
// (web/js/practice/practice_phase.js, DEFAULT_LABELS; a test compares them).
[[nodiscard]] const std::set<std::string>& practice_label_keys();

} // namespace clicker::practice
