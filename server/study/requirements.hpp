#pragma once
// What a study asks of a participant's device and browser ("requirements" in
// study.json), checked on the consent page before anyone consents: a
// participant whose device falls short ends with the "requirements_not_met"
// outcome (its own page and completion code). docs/STUDY_FORMAT.md.

#include "server/study/checker.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace clicker::study {

struct Requirements {
    int min_viewport_width = 0; // CSS pixels of the browser window's inner size; 0: any
    int min_viewport_height = 0;
    double min_refresh_hz = 0;    // the page's measured frame rate; 0: any
    bool no_touch_only = false;   // refuse devices with no fine pointer (a mouse or trackpad)
    bool desktop_browser = false; // refuse mobile browsers (phones, tablets)

    // As the consent page's view carries it (the page checks first, for the
    // participant's sake; the server's check counts).
    [[nodiscard]] nlohmann::json to_json() const;
};

// Reads doc["requirements"] when present (nullopt when absent).
std::optional<Requirements> load_requirements(Checker& c, const nlohmann::json& doc);

} // namespace clicker::study
