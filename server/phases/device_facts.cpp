#include "server/phases/device_facts.hpp"

#include <cmath>
#include <cstdint>

namespace clicker::phases {

namespace {

using nlohmann::json;

constexpr std::size_t max_user_agent = 512;

// v[key] as an integer in [low, high], or nullopt.
std::optional<int> bounded_int(const json& v, const char* key, int low, int high)
{
    const auto it = v.find(key);
    if (it == v.end() || !it->is_number_integer()) {
        return std::nullopt;
    }
    const auto n = it->get<std::int64_t>();
    return n >= low && n <= high ? std::optional<int>(static_cast<int>(n)) : std::nullopt;
}

std::optional<double> bounded_number(const json& v, const char* key, double low, double high)
{
    const auto it = v.find(key);
    if (it == v.end() || !it->is_number()) {
        return std::nullopt;
    }
    const double x = it->get<double>();
    return std::isfinite(x) && x > low && x <= high ? std::optional<double>(x) : std::nullopt;
}

std::optional<bool> boolean(const json& v, const char* key)
{
    const auto it = v.find(key);
    return it != v.end() && it->is_boolean() ? std::optional<bool>(it->get<bool>()) : std::nullopt;
}

} // namespace

json DeviceFacts::to_json() const
{
    return {{"user_agent", user_agent},
            {"viewport_width", viewport_width},
            {"viewport_height", viewport_height},
            {"device_pixel_ratio", device_pixel_ratio},
            {"frame_interval_ms", frame_interval_ms ? json(*frame_interval_ms) : json(nullptr)},
            {"frames_measured", frames_measured},
            {"primary_pointer", primary_pointer},
            {"any_fine_pointer", any_fine_pointer},
            {"max_touch_points", max_touch_points},
            {"visibility_api", visibility_api}};
}

DeviceFactsParse parse_device_facts(const json& v)
{
    DeviceFactsParse out;
    if (!v.is_object()) {
        out.error = "device: expected an object";
        return out;
    }
    DeviceFacts f;
    const auto ua = v.find("user_agent");
    if (ua == v.end() || !ua->is_string() || ua->get_ref<const std::string&>().size() > max_user_agent) {
        out.error = "device.user_agent: expected text of at most 512 characters";
        return out;
    }
    f.user_agent = ua->get<std::string>();
    const auto width = bounded_int(v, "viewport_width", 0, 100000);
    const auto height = bounded_int(v, "viewport_height", 0, 100000);
    if (!width || !height) {
        out.error = "device.viewport_width, viewport_height: expected CSS pixels from 0 to 100000";
        return out;
    }
    f.viewport_width = *width;
    f.viewport_height = *height;
    const auto dpr = bounded_number(v, "device_pixel_ratio", 0, 16);
    if (!dpr) {
        out.error = "device.device_pixel_ratio: expected a number above 0, at most 16";
        return out;
    }
    f.device_pixel_ratio = *dpr;
    const auto interval = v.find("frame_interval_ms");
    if (interval != v.end() && !interval->is_null()) {
        f.frame_interval_ms = bounded_number(v, "frame_interval_ms", 0, 1000);
        if (!f.frame_interval_ms) {
            out.error = "device.frame_interval_ms: expected milliseconds above 0, at most 1000, or null";
            return out;
        }
    }
    const auto frames = bounded_int(v, "frames_measured", 0, 100000);
    const auto touch = bounded_int(v, "max_touch_points", 0, 256);
    if (!frames || !touch) {
        out.error = "device.frames_measured, max_touch_points: expected whole numbers (0 to 100000, 0 to 256)";
        return out;
    }
    f.frames_measured = *frames;
    f.max_touch_points = *touch;
    const auto pointer = v.find("primary_pointer");
    if (pointer == v.end() || !pointer->is_string() ||
        (*pointer != "fine" && *pointer != "coarse" && *pointer != "none")) {
        out.error = "device.primary_pointer: expected fine, coarse or none";
        return out;
    }
    f.primary_pointer = pointer->get<std::string>();
    const auto fine = boolean(v, "any_fine_pointer");
    const auto visibility = boolean(v, "visibility_api");
    if (!fine || !visibility) {
        out.error = "device.any_fine_pointer, visibility_api: expected true or false";
        return out;
    }
    f.any_fine_pointer = *fine;
    f.visibility_api = *visibility;
    out.facts = std::move(f);
    return out;
}

bool mobile_browser(std::string_view ua, int max_touch_points)
{
    for (const std::string_view marker : {"Mobi", "Android", "iPhone", "iPad", "iPod"}) {
        if (ua.find(marker) != std::string_view::npos) {
            return true;
        }
    }
    // iPadOS Safari asks for desktop pages as a Mac; Macs have no touch screen.
    return ua.find("Macintosh") != std::string_view::npos && max_touch_points > 1;
}

std::vector<std::string> unmet_requirements(const DeviceFacts& f, const study::Requirements& r)
{
    std::vector<std::string> unmet;
    if (f.viewport_width < r.min_viewport_width || f.viewport_height < r.min_viewport_height) {
        unmet.emplace_back("min_viewport");
    }
    // No frames measured: the rate cannot be shown to be high enough.
    if (r.min_refresh_hz > 0 && (!f.frame_interval_ms || 1000.0 / *f.frame_interval_ms < r.min_refresh_hz)) {
        unmet.emplace_back("min_refresh_hz");
    }
    if (r.no_touch_only && !f.any_fine_pointer) {
        unmet.emplace_back("no_touch_only");
    }
    if (r.desktop_browser && mobile_browser(f.user_agent, f.max_touch_points)) {
        unmet.emplace_back("desktop_browser");
    }
    return unmet;
}

} // namespace clicker::phases
