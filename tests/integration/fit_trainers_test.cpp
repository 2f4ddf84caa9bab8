// `clicker fit-trainers` end to end: on the five in-repo 2015 sessions it
// writes a population and the logged per-trainer rates into a study file,
// keeping the file's other settings; on the 80 shared sessions it writes
// exactly need-for-speed's shipped population (so the shipped file is the
// fit it says it is, and re-running the command reproduces it).
#include "server_process.hpp"
#include "support/shared_fixtures.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace clicker::testing;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json read_json(const fs::path& file)
{
    std::ifstream in(file);
    return json::parse(in, nullptr, false);
}

std::vector<std::string> folders(const fs::path& dir)
{
    std::vector<std::string> out;
    for (const auto& entry : fs::directory_iterator(dir)) {
        out.push_back(entry.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(FitTrainers, WritesThePopulationAndKeepsTheFilesOtherSettings)
{
    const auto dir = temp_dir("fit-trainers");
    const auto file = dir / "simulation.json";
    {
        std::ofstream o(file);
        o << R"({"verification_pass": 0.8, "population": {"types": [{"name": "old", "reward": 0.5}],
                 "delay": {"mean_seconds": [0.54, 1.093]}}, "compare": [{"kind": "trainer_error", "value": 0.1, "source": "x"}]})";
    }
    std::vector<std::string> args{"fit-trainers", "--out", file.string()};
    for (const auto& f : folders(fs::path(CLICKER_FIXTURES_DIR) / "lambdas-2015" / "sessions")) {
        args.push_back(f);
    }
    const auto result = run_clicker(args);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("read 5 sessions: 5 trainers"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("held-out check"), std::string::npos) << result.output;
    const json j = read_json(file);
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j["verification_pass"], 0.8);                                  // kept
    EXPECT_EQ(j["population"]["delay"]["mean_seconds"][0], 0.54);          // kept
    ASSERT_EQ(j["population"]["types"].size(), 1u);
    EXPECT_EQ(j["population"]["types"][0]["name"], "2015 trainers");        // replaced by the fit
    EXPECT_GT(j["population"]["types"][0]["reward"]["sd"].get<double>(), 0.0);
    ASSERT_EQ(j["compare"].size(), 2u);                                      // the old entry and the logged rates
    EXPECT_EQ(j["compare"][1]["kind"], "per_step_rates");
    // The written file is a valid trainer file for clicker simulate.
    const auto check = run_clicker({"simulate", "--study", (fs::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed").string(),
                                    "--trainers", file.string(), "--participants", "1", "--db", (dir / "one.sqlite").string(),
                                    "--quiet"});
    EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST(FitTrainers, TheShippedNeedForSpeedPopulationIsTheFitOfThe80Sessions)
{
    CLICKER_NEED_SHARED_FIXTURE(people, "lambdas-2015/people");
    const auto dir = temp_dir("fit-trainers-80");
    const auto file = dir / "simulation.json";
    fs::copy_file(fs::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed" / "simulation.json", file);
    std::vector<std::string> args{"fit-trainers", "--out", file.string()};
    for (const auto& f : folders(shared_fixture("lambdas-2015/sessions"))) {
        args.push_back(f);
    }
    for (const auto& f : folders(people)) {
        args.push_back(f);
    }
    const auto result = run_clicker(args);
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("read 80 sessions: 77 trainers"), std::string::npos) << result.output;
    const json shipped = read_json(fs::path(CLICKER_SOURCE_DIR) / "studies" / "need-for-speed" / "simulation.json");
    EXPECT_EQ(read_json(file), shipped) << "re-run: clicker fit-trainers --out studies/need-for-speed/simulation.json "
                                           "../shared/fixtures/lambdas-2015/sessions/* ../shared/fixtures/lambdas-2015/people/*";
}
