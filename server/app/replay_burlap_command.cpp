// `clicker replay-burlap --out DIR SESSION_DIR...`: replays July-2015
// goal-directed SABL session logs with the emulated 2015 BURLAP planner,
// writes the beliefs the agent would have logged, and reports how many
// episodes reproduce the logged ones. The logic is in learner/replay; this
// file only maps arguments, files and exit codes.
#include "server/app/commands.hpp"

#include "learner/replay/session_replay.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace clicker::app {

namespace {

namespace fs = std::filesystem;
namespace replay = clicker::learner::replay;

constexpr double tolerance = 1e-9;

// The folder's own name, also for "dir/" and "dir/.".
std::string folder_name(const fs::path& dir)
{
    fs::path p = dir.lexically_normal();
    while (!p.empty() && p.filename().empty()) {
        p = p.parent_path();
    }
    if (p.filename() == "." || p.filename() == "..") {
        p = fs::absolute(p).lexically_normal();
    }
    return p.filename().string();
}

int usage_error(const std::string& message)
{
    std::cerr << "clicker replay-burlap: " << message << "\n";
    return 2;
}

int run(const cli::ParsedArgs& args)
{
    const auto out = args.get("out");
    if (!out) {
        return usage_error("--out DIR is required (see 'clicker replay-burlap --help')");
    }
    if (args.positionals().empty()) {
        return usage_error("give at least one SESSION_DIR");
    }

    // Read every session first, so that a bad folder writes nothing.
    struct Session {
        std::string name;
        std::vector<replay::LoggedEpisode> episodes;
    };
    std::vector<Session> sessions;
    for (const std::string& dir : args.positionals()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) {
            return usage_error("'" + dir + "' is not a readable folder");
        }
        try {
            sessions.push_back(Session{folder_name(dir), replay::read_session(dir)});
        } catch (const std::exception& e) {
            return usage_error("'" + dir + "': " + e.what());
        }
    }

    std::size_t episodes = 0;
    std::size_t reproduced = 0;
    double worst = 0.0;
    for (const Session& s : sessions) {
        try {
            const std::vector<replay::EpisodeReplay> replays =
                replay::replay_session(s.episodes, replay::ReplayOptions{tolerance, true, true});
            replay::write_replay(fs::path(*out) / s.name, replays);
            for (std::size_t e = 0; e < replays.size(); ++e) {
                const replay::EpisodeReplay& r = replays[e];
                ++episodes;
                worst = std::max({worst, r.max_task_deviation, r.max_strategy_deviation});
                if (r.reproduced) {
                    ++reproduced;
                } else {
                    std::cout << s.name << " episode " << e << ": differs from the log from block "
                              << r.first_bad_block.value_or(0) << " on (max deviation tasks "
                              << r.max_task_deviation << ", strategies " << r.max_strategy_deviation << ")\n";
                }
            }
        } catch (const std::exception& e) {
            std::cerr << "clicker replay-burlap: " << s.name << ": " << e.what() << "\n";
            return 1;
        }
    }
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
    std::cout << "largest deviation from the logged beliefs: " << worst_text << "\n";
    std::cout << "reproduced " << reproduced << " of " << episodes << " episodes within 1e-9\n";
    return reproduced == episodes ? 0 : 1;
}

} // namespace

Command replay_burlap_command()
{
    Command c;
    c.spec.name = "replay-burlap";
    c.spec.summary = "replay 2015 goal-directed SABL study logs with the emulated BURLAP planner";
    c.spec.options = {
        cli::OptionSpec{"out", "DIR",
                        "required: write DIR/<session folder name>/beliefsNNN.tbeliefs and .sbeliefs there", false},
    };
    c.spec.positional_name = "SESSION_DIR...";
    c.spec.positional_help = "session folders of the 2015 logs (episodeNNN.episode, commandsNNN.commands, "
                             "beliefsNNN.tbeliefs/.sbeliefs); each is replayed from its first episode";
    c.run = run;
    return c;
}

} // namespace clicker::app
