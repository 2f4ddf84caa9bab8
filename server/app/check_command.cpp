// clicker check: validate a study folder; print its summary or every error
// with the JSON path of the bad field.
#include "server/app/commands.hpp"
#include "server/phases/kinds.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include <iostream>

namespace clicker::app {

namespace {

int run_check(const cli::ParsedArgs& args)
{
    if (args.positionals().size() != 1) {
        std::cerr << "clicker check: name one study folder, e.g. clicker check studies/need-for-speed\n";
        return 2;
    }
    const std::filesystem::path folder = args.positionals().front();
    const study::StudyLoad loaded = study::load_study(folder, phases::standard_catalog());
    if (!loaded.study) {
        std::cout << "the study in " << folder.string() << " is not valid (" << loaded.errors.size()
                  << (loaded.errors.size() == 1 ? " error" : " errors") << "):\n"
                  << study::format_errors(loaded.errors);
        return 1;
    }
    std::cout << study::summarise(*loaded.study) << "ok\n";
    return 0;
}

} // namespace

Command check_command()
{
    return Command{cli::CommandSpec{"check",
                                    "Validate a study folder: print its phases, conditions and cells, or every error.",
                                    {},
                                    "STUDY_DIR",
                                    "the study folder, e.g. studies/need-for-speed"},
                   run_check};
}

} // namespace clicker::app
