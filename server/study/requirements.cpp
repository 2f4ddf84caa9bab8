#include "server/study/requirements.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace clicker::study {

nlohmann::json Requirements::to_json() const
{
    return {{"min_viewport", {{"width", min_viewport_width}, {"height", min_viewport_height}}},
            {"min_refresh_hz", min_refresh_hz},
            {"no_touch_only", no_touch_only},
            {"desktop_browser", desktop_browser}};
}

std::optional<Requirements> load_requirements(Checker& c, const nlohmann::json& doc)
{
    const nlohmann::json* r =
        c.field(doc, "", "requirements", Kind::object,
                "an object of min_viewport, min_refresh_hz, no_touch_only, desktop_browser", false);
    if (!r) {
        return std::nullopt;
    }
    Requirements out;
    const std::string path = "/requirements";
    if (const auto* v =
            c.field(*r, path, "min_viewport", Kind::object, "{\"width\", \"height\"} in CSS pixels", false)) {
        for (const auto& [key, target] :
             {std::pair{"width", &out.min_viewport_width}, std::pair{"height", &out.min_viewport_height}}) {
            if (const auto* n = c.field(*v, path + "/min_viewport", key, Kind::integer, "CSS pixels from 0 to 10000")) {
                const auto px = n->get<std::int64_t>();
                if (px < 0 || px > 10000) {
                    c.fail(path + "/min_viewport/" + key, "expected CSS pixels from 0 to 10000");
                } else {
                    *target = static_cast<int>(px);
                }
            }
        }
    }
    if (const auto* hz = c.field(*r, path, "min_refresh_hz", Kind::number, "frames per second from 0 to 240", false)) {
        const double v = hz->get<double>();
        if (!(v >= 0 && v <= 240)) {
            c.fail(path + "/min_refresh_hz", "expected frames per second from 0 to 240");
        } else {
            out.min_refresh_hz = v;
        }
    }
    if (const auto* b = c.field(*r, path, "no_touch_only", Kind::boolean, "true or false", false)) {
        out.no_touch_only = b->get<bool>();
    }
    if (const auto* b = c.field(*r, path, "desktop_browser", Kind::boolean, "true or false", false)) {
        out.desktop_browser = b->get<bool>();
    }
    return out;
}

} // namespace clicker::study
