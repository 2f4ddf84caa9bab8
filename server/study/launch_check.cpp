#include "server/study/launch_check.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

namespace clicker::study {

namespace {

// Markers a template leaves for the researcher to fill in.
const std::regex& placeholder()
{
    static const std::regex marker(
        R"(\[\s*(RESEARCHER|TODO|TBD|FIXME|PLACEHOLDER|INSERT|YOUR)\b|\bTODO:|\bFIXME\b|lorem ipsum|\bX{3,}\b)",
        std::regex::icase);
    return marker;
}

void find_placeholders(const std::string& file, const std::string& text, std::vector<StudyError>& problems)
{
    std::istringstream lines(text);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
        std::smatch m;
        if (std::regex_search(line, m, placeholder())) {
            const auto at = static_cast<std::size_t>(m.position(0));
            const bool cut = line.size() - at > 90;
            problems.push_back({file + ":" + std::to_string(number),
                                "placeholder text left in: \"" + line.substr(at, 90) + (cut ? "…" : "") + "\""});
        }
    }
}

std::string read_all(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// What each outcome's code should do in Prolific (its "completion paths").
const char* prolific_action(const std::string& outcome)
{
    if (outcome == "completed") {
        return "approve and pay";
    }
    if (outcome == "screened_out") {
        return "screened out: the fixed screen-out payment (screening comes first)";
    }
    if (outcome == "requirements_not_met") {
        return "device check before consent: ask to return (or a small fixed payment), never reject";
    }
    if (outcome == "excluded") {
        return "failed the comprehension check: review, never reject on it alone";
    }
    if (outcome == "abandoned") {
        return "timed out in Clicker: review";
    }
    return "";
}

} // namespace

std::map<std::string, std::string> completion_codes_under(const std::filesystem::path& studies)
{
    std::map<std::string, std::string> codes;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(studies, ec)) {
        const auto doc = nlohmann::json::parse(read_all(entry.path() / "study.json"), nullptr, false);
        if (!doc.is_object() || !doc.contains("outcomes") || !doc["outcomes"].is_object()) {
            continue;
        }
        for (const auto& [outcome, value] : doc["outcomes"].items()) {
            if (value.is_object() && value.contains("code") && value["code"].is_string() &&
                !value["code"].get<std::string>().empty()) {
                // Studies sharing a sample code: the first by name (need-for-speed before its variants).
                const std::string study = entry.path().filename().string();
                auto [it, added] = codes.emplace(value["code"].get<std::string>(), study);
                if (!added && study < it->second) {
                    it->second = study;
                }
            }
        }
    }
    return codes;
}

LaunchCheck check_launch(const Study& study, const std::map<std::string, std::string>& sample_codes)
{
    LaunchCheck out;
    find_placeholders("study.json", read_all(study.folder / "study.json"), out.problems);
    for (const auto& [file, text] : study.texts) {
        find_placeholders(file, text, out.problems);
    }
    for (const auto& [name, outcome] : study.outcomes) {
        if (const auto it = sample_codes.find(outcome.code); !outcome.code.empty() && it != sample_codes.end()) {
            out.problems.push_back(
                {"/outcomes/" + name + "/code", "\"" + outcome.code + "\" is the sample code of the shipped study " +
                                                    it->second + "; use the code Prolific gives your study"});
        }
    }
    if (study.estimated_minutes <= 0) {
        out.problems.push_back({"/estimated_minutes", "missing; the expected duration in minutes (Prolific's estimate, "
                                                      "and what the consent promises)"});
    }
    // The consent is the first phase (checked); its text names the duration and a contact.
    const std::string consent_file = study.phases.is_array() && !study.phases.empty() && study.phases[0].is_object() &&
                                             study.phases[0].value("text", nlohmann::json()).is_string()
                                         ? study.phases[0]["text"].get<std::string>()
                                         : std::string();
    if (const auto it = study.texts.find(consent_file); it != study.texts.end()) {
        static const std::regex duration(R"(\b\d+\s*(-|–|to)?\s*\d*\s*(minutes?|mins?|hours?)\b)", std::regex::icase);
        static const std::regex email(R"([A-Za-z0-9._%+-]+@[A-Za-z0-9-]+(\.[A-Za-z0-9-]+)*\.[A-Za-z]{2,})");
        if (!std::regex_search(it->second, duration)) {
            out.problems.push_back({consent_file, "the consent states no duration (e.g. \"about 25 minutes\")"});
        }
        if (!std::regex_search(it->second, email)) {
            out.problems.push_back({consent_file, "the consent names no contact (an e-mail address of the researcher "
                                                  "or the ethics committee)"});
        }
    }
    if (study.recruitment.direct) {
        out.notes.push_back("direct links are on: anyone with the URL can take part without a Prolific ID "
                            "(recruitment.direct: false for a Prolific study)");
    }
    if (study.estimated_minutes > 0) {
        // Prolific's maximum allowed time is at least 2 + X + 2 sqrt(X) minutes.
        const double x = study.estimated_minutes;
        const int prolific_max = static_cast<int>(std::ceil(2 + x + 2 * std::sqrt(x)));
        if (study.timeout_minutes < prolific_max) {
            out.notes.push_back("timeout_minutes (" + std::to_string(study.timeout_minutes) +
                                ") is shorter than Prolific's maximum time for a " +
                                std::to_string(study.estimated_minutes) + "-minute study (about " +
                                std::to_string(prolific_max) +
                                "): Clicker may end a participant Prolific still waits for");
        }
    }
    return out;
}

std::string prolific_setup(const Study& study, const std::string& public_url)
{
    std::ostringstream out;
    if (!study.recruitment.prolific) {
        out << "Prolific: off in this study (recruitment.prolific)\n";
        return out.str();
    }
    const std::string base = public_url.empty() ? "https://YOUR-DOMAIN/" : public_url;
    out << "Prolific set-up:\n"
        << "  study URL (\"I'll use URL parameters\"):\n"
        << "    " << base << (base.back() == '/' ? "" : "/")
        << "?PROLIFIC_PID={{%PROLIFIC_PID%}}&STUDY_ID={{%STUDY_ID%}}&SESSION_ID={{%SESSION_ID%}}\n";
    if (study.estimated_minutes > 0) {
        out << "  completion time: " << study.estimated_minutes << " minutes\n";
    }
    out << "  completion codes (\"Completion paths\"; the page redirects with the code and shows it):\n";
    for (const auto& [name, outcome] : study.outcomes) {
        if (name == "already_done" || name == "declined") {
            continue; // no submission to credit: the page asks to return it
        }
        const std::string action = prolific_action(name);
        out << "    " << name << std::string(name.size() < 14 ? 14 - name.size() : 1, ' ')
            << (outcome.code.empty() ? "(no code: the page asks the participant to return the submission)"
                                     : outcome.code + (action.empty() ? "" : "  " + action))
            << "\n";
    }
    out << "    declined      (no code: the page asks the participant to return the submission)\n";
    return out.str();
}

} // namespace clicker::study
