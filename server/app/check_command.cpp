// clicker check: validate a study folder; print its summary or every error
// with the JSON path of the bad field. --launch adds the checks a paid study
// needs before it opens (study/launch_check.hpp) and prints what to enter in
// Prolific.
#include "server/app/commands.hpp"
#include "server/app/resource_paths.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/launch_check.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include <iostream>

namespace clicker::app {

namespace {

// The shipped studies' codes, or nothing (with a note) when they are not found.
std::map<std::string, std::string> sample_codes(std::vector<std::string>& notes)
{
    const auto root = find_resource_root();
    if (!root || !std::filesystem::is_directory(*root / "studies")) {
        notes.push_back("the shipped studies were not found (CLICKER_HOME): completion codes not compared with theirs");
        return {};
    }
    return study::completion_codes_under(*root / "studies");
}

int run_check(const cli::ParsedArgs& args)
{
    if (args.positionals().size() != 1) {
        std::cerr << "clicker check: name one study folder, e.g. clicker check studies/need-for-speed\n";
        return 2;
    }
    const std::string url = args.get_or("url", "");
    if (!url.empty() && url.rfind("https://", 0) != 0) {
        std::cerr << "clicker check: --url must be the participants' https:// address of the server\n";
        return 2;
    }
    const bool launch = args.has("launch");
    const std::filesystem::path folder = args.positionals().front();
    const study::StudyLoad loaded = study::load_study(folder, phases::standard_catalog());
    if (!loaded.study) {
        std::cout << "the study in " << folder.string() << " is not valid (" << loaded.errors.size()
                  << (loaded.errors.size() == 1 ? " error" : " errors") << "):\n"
                  << study::format_errors(loaded.errors);
    }
    if (!launch) {
        if (loaded.study) {
            std::cout << study::summarise(*loaded.study) << "ok\n";
        }
        return loaded.study ? 0 : 1;
    }
    // The launch checks run on what was read even when the study has errors,
    // so one run lists everything.
    const study::Study* s = loaded.study ? &*loaded.study : (loaded.draft ? &*loaded.draft : nullptr);
    std::vector<std::string> notes;
    study::LaunchCheck check;
    if (s != nullptr) {
        check = study::check_launch(*s, sample_codes(notes));
        notes.insert(notes.begin(), check.notes.begin(), check.notes.end());
    }
    if (loaded.study) {
        std::cout << study::summarise(*loaded.study);
    }
    if (!check.problems.empty()) {
        std::cout << "not ready to launch (" << check.problems.size()
                  << (check.problems.size() == 1 ? " problem" : " problems") << "):\n"
                  << study::format_errors(check.problems);
    }
    for (const auto& note : notes) {
        std::cout << "note: " << note << "\n";
    }
    if (s != nullptr) {
        std::cout << study::prolific_setup(*s, url);
    }
    const bool ready = loaded.study && check.problems.empty();
    std::cout << (ready ? "ready to launch\n" : "not ready to launch\n");
    return ready ? 0 : 1;
}

} // namespace

Command check_command()
{
    return Command{cli::CommandSpec{"check",
                                    "Validate a study folder: print its phases, conditions and cells, or every error. "
                                    "--launch also checks what a paid study needs before it opens.",
                                    {
                                        {"launch", "",
                                         "also fail on placeholder text, sample completion codes, a consent without "
                                         "duration or contact, no estimated_minutes; print the Prolific set-up"},
                                        {"url", "URL",
                                         "with --launch: the participants' address of the server, for the Prolific "
                                         "study URL (e.g. https://studies.example.org/s/my-study/)"},
                                    },
                                    "STUDY_DIR",
                                    "the study folder, e.g. studies/need-for-speed"},
                   run_check};
}

} // namespace clicker::app
