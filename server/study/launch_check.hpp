#pragma once
// What `clicker check --launch` adds before a paid study opens: the things a
// valid study can still get wrong in front of participants and an ethics
// board. Placeholder text left in study.json or a text file ("[RESEARCHER:
// ..."), completion codes still equal to the shipped samples' (Prolific
// would credit another study's code), a consent that states no duration or
// no contact, no estimated_minutes. Plus what to type into Prolific.

#include "server/study/study.hpp"
#include "server/study/study_error.hpp"

#include <map>
#include <string>
#include <vector>

namespace clicker::study {

struct LaunchCheck {
    std::vector<StudyError> problems; // each one fails the launch check
    std::vector<std::string> notes;   // worth a look, not failing
};

// `sample_codes`: completion code -> the shipped study that uses it.
[[nodiscard]] LaunchCheck check_launch(const Study& study, const std::map<std::string, std::string>& sample_codes);

// The completion codes of every study folder under `studies` (code -> folder name).
[[nodiscard]] std::map<std::string, std::string> completion_codes_under(const std::filesystem::path& studies);

// What to enter in Prolific: the study URL with its parameters (under
// `public_url`, the participants' address of the server, e.g.
// https://studies.example.org/s/my-study/) and the code of each outcome
// with the completion path it needs.
[[nodiscard]] std::string prolific_setup(const Study& study, const std::string& public_url);

} // namespace clicker::study
