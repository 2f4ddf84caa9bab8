// A study's device requirements in study.json: read with their bounds, an
// unknown key named, a requirements_not_met outcome demanded; and the flow
// ends a participant whose device falls short before consent (status
// screened_out, the requirements page and code, no consent stored, the facts
// stored), while one that meets them consents as usual.
#include "server/flow/flow_engine.hpp"
#include "server/phases/kinds.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"
#include "server/study/study.hpp"
#include "server/study/study_summary.hpp"

#include "support/query_int.hpp"
#include "support/study_fixture.hpp"

#include <gtest/gtest.h>

#include <future>

using namespace clicker;
using nlohmann::json;

namespace {

json with_requirements()
{
    json doc = clicker::testing::shipped_json();
    doc["requirements"] = {{"min_viewport", {{"width", 1024}, {"height", 600}}},
                           {"min_refresh_hz", 50},
                           {"no_touch_only", true},
                           {"desktop_browser", true}};
    doc["outcomes"]["requirements_not_met"] = {{"code", "CDEVICE"}, {"page", "texts/screened_out.md"}};
    return doc;
}

json device(int width, int height)
{
    return {{"user_agent", "Mozilla/5.0 (X11; Linux x86_64) Chrome/120"},
            {"viewport_width", width},
            {"viewport_height", height},
            {"device_pixel_ratio", 1.0},
            {"frame_interval_ms", 16.7},
            {"frames_measured", 60},
            {"primary_pointer", "fine"},
            {"any_fine_pointer", true},
            {"max_touch_points", 0},
            {"visibility_api", true}};
}

flow::Reply wait_for(const std::function<void(flow::ReplyFn)>& call)
{
    auto promise = std::make_shared<std::promise<flow::Reply>>();
    auto future = promise->get_future();
    call([promise](flow::Reply r) { promise->set_value(std::move(r)); });
    return future.get();
}

} // namespace

TEST(Requirements, AreReadWithTheirBoundsAndNeedTheirOutcome)
{
    const auto loaded =
        study::load_study(clicker::testing::study_folder_with(with_requirements().dump()), phases::standard_catalog());
    ASSERT_TRUE(loaded.study) << study::format_errors(loaded.errors);
    ASSERT_TRUE(loaded.study->requirements);
    EXPECT_EQ(loaded.study->requirements->min_viewport_width, 1024);
    EXPECT_EQ(loaded.study->requirements->min_viewport_height, 600);
    EXPECT_DOUBLE_EQ(loaded.study->requirements->min_refresh_hz, 50);
    EXPECT_TRUE(loaded.study->requirements->no_touch_only);
    EXPECT_TRUE(loaded.study->requirements->desktop_browser);
    EXPECT_FALSE(study::load_study(clicker::testing::shipped_study(), phases::standard_catalog()).study->requirements);

    json no_outcome = with_requirements();
    no_outcome["outcomes"].erase("requirements_not_met");
    auto errors = clicker::testing::errors_of(no_outcome);
    ASSERT_EQ(errors.size(), 1U) << study::format_errors(errors);
    EXPECT_EQ(errors[0].path, "/outcomes/requirements_not_met");

    json bad = with_requirements();
    bad["requirements"]["min_viewport"]["width"] = -5;
    bad["requirements"]["min_refresh_hz"] = 500;
    bad["requirements"]["desktop_only"] = true;
    errors = clicker::testing::errors_of(bad);
    ASSERT_EQ(errors.size(), 3U) << study::format_errors(errors);
    std::set<std::string> paths;
    for (const auto& e : errors) {
        paths.insert(e.path);
    }
    EXPECT_EQ(paths, (std::set<std::string>{"/requirements/min_viewport/width", "/requirements/min_refresh_hz",
                                            "/requirements/desktop_only"}));
}

TEST(Requirements, ADeviceThatFallsShortEndsBeforeConsentAndOneThatMeetsThemConsents)
{
    const auto loaded =
        study::load_study(clicker::testing::study_folder_with(with_requirements().dump()), phases::standard_catalog());
    ASSERT_TRUE(loaded.study) << study::format_errors(loaded.errors);
    const auto db = clicker::testing::fresh_temp_dir("requirements") / "db.sqlite";
    {
        storage::Writer writer(db, 1000);
        flow::FlowEngine engine(*loaded.study, writer);
        const std::map<std::string, std::string> small_pid{
            {"PROLIFIC_PID", "SMALL"}, {"STUDY_ID", "s"}, {"SESSION_ID", "a"}};
        const auto small = wait_for([&](flow::ReplyFn r) { engine.start(small_pid, "", "10.0.0.1", r); });
        ASSERT_EQ(small.status, 200);
        EXPECT_EQ(small.body["view"]["phase"]["params"]["requirements"]["min_viewport"]["width"], 1024);
        // The study checks the device: an answer without it is refused.
        EXPECT_EQ(wait_for([&](flow::ReplyFn r) { engine.submit(small.token, 0, {{"agree", true}}, r); }).status, 422);
        // Too small: ended whatever the answer, before consent.
        const auto gated = wait_for([&](flow::ReplyFn r) {
            engine.submit(small.token, 0, {{"agree", true}, {"device", device(800, 600)}}, r);
        });
        ASSERT_EQ(gated.status, 200) << gated.body.dump();
        EXPECT_EQ(gated.body["outcome"], "requirements_not_met");
        EXPECT_EQ(gated.body["view"]["status"], "screened_out");
        EXPECT_EQ(gated.body["view"]["phase"]["outcome"]["kind"], "requirements_not_met");
        EXPECT_EQ(gated.body["view"]["phase"]["outcome"]["code"], "CDEVICE");

        const std::map<std::string, std::string> large_pid{
            {"PROLIFIC_PID", "LARGE"}, {"STUDY_ID", "s"}, {"SESSION_ID", "b"}};
        const auto large = wait_for([&](flow::ReplyFn r) { engine.start(large_pid, "", "10.0.0.1", r); });
        const auto consented = wait_for([&](flow::ReplyFn r) {
            engine.submit(large.token, 0, {{"agree", true}, {"device", device(1280, 720)}}, r);
        });
        ASSERT_EQ(consented.status, 200) << consented.body.dump();
        EXPECT_EQ(consented.body["outcome"], "next");
        EXPECT_EQ(consented.body["view"]["status"], "active");
        writer.stop();
    }
    using clicker::testing::query_int;
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM consents"), 1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participant_devices"), 2);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participant_devices WHERE unmet = '[\"min_viewport\"]' AND "
                            "viewport_width = 800 AND requirements_checked = 1"),
              1);
    EXPECT_EQ(query_int(db, "SELECT COUNT(*) FROM participants WHERE status = 'screened_out' AND cell IS NULL"), 1);

    // After a restart the participant still sees the requirements page.
    storage::Writer writer(db, 1000);
    flow::FlowEngine engine(*loaded.study, writer);
    {
        auto rdb = storage::open_database(db, storage::Access::read_only);
        engine.restore(*rdb);
    }
    const std::map<std::string, std::string> small_pid{
        {"PROLIFIC_PID", "SMALL"}, {"STUDY_ID", "s"}, {"SESSION_ID", "a"}};
    const auto again = wait_for([&](flow::ReplyFn r) { engine.start(small_pid, "", "10.0.0.1", r); });
    EXPECT_EQ(again.body["view"]["phase"]["outcome"]["kind"], "requirements_not_met") << again.body.dump();
    writer.stop();
}
