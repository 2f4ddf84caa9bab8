// The consent page's device facts as the server reads them (untrusted JSON:
// typed, bounded, never throwing) and the study's requirements applied to
// them, rule by rule.
#include "server/phases/device_facts.hpp"

#include <gtest/gtest.h>

using namespace clicker;
using nlohmann::json;

namespace {

json desktop()
{
    return {{"user_agent",
             "Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/120 Safari/537.36"},
            {"viewport_width", 1280},
            {"viewport_height", 720},
            {"device_pixel_ratio", 1.25},
            {"frame_interval_ms", 16.68},
            {"frames_measured", 60},
            {"primary_pointer", "fine"},
            {"any_fine_pointer", true},
            {"max_touch_points", 0},
            {"visibility_api", true}};
}

phases::DeviceFacts parsed(const json& v)
{
    const auto p = phases::parse_device_facts(v);
    EXPECT_TRUE(p.facts) << p.error;
    return p.facts.value_or(phases::DeviceFacts{});
}

} // namespace

TEST(DeviceFacts, ReadsWhatThePageMeasuredAndWritesItBack)
{
    const auto f = parsed(desktop());
    EXPECT_EQ(f.viewport_width, 1280);
    EXPECT_EQ(f.viewport_height, 720);
    EXPECT_DOUBLE_EQ(f.device_pixel_ratio, 1.25);
    ASSERT_TRUE(f.frame_interval_ms);
    EXPECT_DOUBLE_EQ(*f.frame_interval_ms, 16.68);
    EXPECT_EQ(f.primary_pointer, "fine");
    EXPECT_EQ(f.to_json(), desktop());
    json no_frames = desktop();
    no_frames["frame_interval_ms"] = nullptr;
    EXPECT_FALSE(parsed(no_frames).frame_interval_ms);
}

TEST(DeviceFacts, RefusesEveryMistypedOrOutOfRangeFieldWithItsName)
{
    const std::vector<std::pair<std::string, json>> bad{
        {"user_agent", 5},           {"user_agent", std::string(513, 'a')},
        {"viewport_width", -1},      {"viewport_width", 1280.5},
        {"viewport_height", 100001}, {"device_pixel_ratio", 0},
        {"device_pixel_ratio", "2"}, {"frame_interval_ms", 0},
        {"frame_interval_ms", 1e9},  {"frames_measured", -3},
        {"max_touch_points", 1000},  {"primary_pointer", "pen"},
        {"any_fine_pointer", 1},     {"visibility_api", "yes"},
    };
    for (const auto& [key, value] : bad) {
        json v = desktop();
        v[key] = value;
        const auto p = phases::parse_device_facts(v);
        EXPECT_FALSE(p.facts) << key << " = " << value.dump().substr(0, 40);
        EXPECT_NE(p.error.find(key), std::string::npos) << p.error;
    }
    for (const char* key : {"user_agent", "viewport_width", "primary_pointer", "visibility_api"}) {
        json v = desktop();
        v.erase(key);
        EXPECT_FALSE(phases::parse_device_facts(v).facts) << key;
    }
    EXPECT_FALSE(phases::parse_device_facts(json::array()).facts);
    EXPECT_FALSE(phases::parse_device_facts("desktop").facts);
}

TEST(DeviceFacts, EachRequirementIsCheckedOnItsOwn)
{
    study::Requirements r;
    r.min_viewport_width = 1024;
    r.min_viewport_height = 600;
    r.min_refresh_hz = 50;
    r.no_touch_only = true;
    r.desktop_browser = true;
    EXPECT_TRUE(phases::unmet_requirements(parsed(desktop()), r).empty());

    auto f = parsed(desktop());
    f.viewport_height = 599;
    EXPECT_EQ(phases::unmet_requirements(f, r), std::vector<std::string>{"min_viewport"});

    f = parsed(desktop());
    f.frame_interval_ms = 33.4; // 30 Hz
    EXPECT_EQ(phases::unmet_requirements(f, r), std::vector<std::string>{"min_refresh_hz"});
    f.frame_interval_ms.reset(); // no frames: the rate cannot be shown
    EXPECT_EQ(phases::unmet_requirements(f, r), std::vector<std::string>{"min_refresh_hz"});

    f = parsed(desktop());
    f.any_fine_pointer = false;
    f.primary_pointer = "coarse";
    EXPECT_EQ(phases::unmet_requirements(f, r), std::vector<std::string>{"no_touch_only"});

    f = parsed(desktop());
    f.user_agent = "Mozilla/5.0 (Linux; Android 14; Pixel 8) AppleWebKit/537.36 Chrome/120 Mobile Safari/537.36";
    EXPECT_EQ(phases::unmet_requirements(f, r), std::vector<std::string>{"desktop_browser"});

    // Nothing stated, nothing refused.
    f.viewport_width = 10;
    f.frame_interval_ms.reset();
    f.any_fine_pointer = false;
    EXPECT_TRUE(phases::unmet_requirements(f, study::Requirements{}).empty());
}

TEST(DeviceFacts, AnIpadAskingForTheDesktopPageIsStillMobile)
{
    const std::string ipad =
        "Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 Version/17.0 Safari/605.1.15";
    EXPECT_TRUE(phases::mobile_browser(ipad, 5));
    EXPECT_FALSE(phases::mobile_browser(ipad, 0)); // a Mac
    EXPECT_TRUE(phases::mobile_browser("Mozilla/5.0 (iPhone; CPU iPhone OS 17_0 like Mac OS X)", 5));
    EXPECT_FALSE(phases::mobile_browser("Mozilla/5.0 (Windows NT 10.0; Win64; x64) Chrome/120", 10)); // a touch laptop
}
