#pragma once
// What the consent page measured of the participant's device and browser
// (web/js/flow/device_facts.js), as the server checks and stores it
// (participant_devices, migration 0011), and the study's requirements
// applied to it. The page's own check is for the participant's sake; this
// one decides.

#include "server/study/requirements.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace clicker::phases {

struct DeviceFacts {
    std::string user_agent; // at most 512 characters
    int viewport_width = 0; // window.innerWidth/innerHeight, CSS pixels
    int viewport_height = 0;
    double device_pixel_ratio = 1;
    std::optional<double> frame_interval_ms; // median requestAnimationFrame interval over ~1 s
    int frames_measured = 0;
    std::string primary_pointer;   // "fine", "coarse" or "none" (CSS pointer media query)
    bool any_fine_pointer = false; // (any-pointer: fine): a mouse or trackpad is present
    int max_touch_points = 0;
    bool visibility_api = false; // the Page Visibility API (pauses rely on it)

    [[nodiscard]] nlohmann::json to_json() const;
};

struct DeviceFactsParse {
    std::optional<DeviceFacts> facts;
    std::string error; // why `facts` is empty
};

// Untrusted JSON from the page: every field typed and bounded, never throws.
[[nodiscard]] DeviceFactsParse parse_device_facts(const nlohmann::json& v);

// A phone's or tablet's browser, by its user agent (iPadOS also by its touch
// points: it names itself a Mac).
[[nodiscard]] bool mobile_browser(std::string_view user_agent, int max_touch_points);

// The requirements `facts` falls short of, by their study.json names
// (min_viewport, min_refresh_hz, no_touch_only, desktop_browser); empty: all met.
[[nodiscard]] std::vector<std::string> unmet_requirements(const DeviceFacts& facts, const study::Requirements& r);

} // namespace clicker::phases
