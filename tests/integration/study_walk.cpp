#include "study_walk.hpp"

#include "server_process.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace clicker::testing {

namespace http = boost::beast::http;

std::filesystem::path one_block_study()
{
    return std::filesystem::path(CLICKER_SOURCE_DIR) / "tests" / "fixtures" / "one-block-study";
}

std::filesystem::path one_block_study_at(const std::filesystem::path& dir, int interval_ms)
{
    const auto study = dir / "study";
    std::filesystem::copy(one_block_study(), study, std::filesystem::copy_options::recursive);
    std::ifstream in(study / "study.json");
    auto j = nlohmann::json::parse(in);
    in.close();
    for (auto& level : j["design"]["between"][0]["levels"]) {
        level["values"]["step_interval_ms"] = interval_ms;
    }
    std::ofstream(study / "study.json") << j.dump(2);
    return study;
}

std::string one_block_survey_answers()
{
    return R"({"answers":{"age":30,"gender":"woman","dog_ownership":"never","training_experience":"none",)"
           R"("techniques":["clicker"],"attention_1":"1","games":"3"},"other":{},"time_on_page_ms":1000})";
}

std::string walk_to_training(unsigned short port)
{
    const auto start = http_send(port, http::verb::post, "/api/participants", R"({"query":""})");
    EXPECT_EQ(start.result_int(), 200U) << start.body();
    const std::string cookie = set_cookie_pair(start);
    const auto consent = http_send(port, http::verb::post, "/api/phases/0", R"({"agree":true})", cookie);
    EXPECT_EQ(consent.result_int(), 200U) << consent.body();
    const auto survey = http_send(port, http::verb::post, "/api/phases/1", one_block_survey_answers(), cookie);
    EXPECT_EQ(survey.result_int(), 200U) << survey.body();
    return cookie;
}

} // namespace clicker::testing
