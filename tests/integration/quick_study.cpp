#include "quick_study.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

namespace clicker::testing {

std::filesystem::path quick_study(const std::filesystem::path& dir)
{
    const auto study = dir / "study";
    std::filesystem::copy(std::filesystem::path(CLICKER_SOURCE_DIR) / "tests" / "fixtures" / "one-block-study", study,
                          std::filesystem::copy_options::recursive);
    std::ifstream in(study / "study.json");
    auto j = nlohmann::json::parse(in);
    in.close();
    auto& levels = j["design"]["between"][0]["levels"];
    levels[0]["values"]["step_interval_ms"] = 250;
    levels[1]["values"]["step_interval_ms"] = 400;
    std::ofstream(study / "study.json") << j.dump(2);
    return study;
}

std::filesystem::path quick_trainers(const std::filesystem::path& dir, int patience_steps)
{
    const auto file = dir / "trainers.json";
    std::ofstream(file) << nlohmann::json{{"page_seconds", {0.2, 0.6}},
                                          {"patience_steps", patience_steps},
                                          {"verification_pass", 1.0},
                                          {"screening_pass", 1.0}}
                               .dump();
    return file;
}

} // namespace clicker::testing
