#include "server/phases/wording.hpp"

#include <cmath>

namespace clicker::phases {

std::string wording(const study::Study& s, const std::string& key) { return s.strings.value(key, key); }

std::string fill(std::string text, const std::string& key, const std::string& value)
{
    const auto at = text.find("{" + key + "}");
    if (at != std::string::npos) {
        text.replace(at, key.size() + 2, value);
    }
    return text;
}

std::string number_text(double v)
{
    return v == std::floor(v) ? std::to_string(static_cast<long long>(v)) : std::to_string(v);
}

void check_text_file(study::Checker& c, const nlohmann::json& obj, const std::string& path, const std::string& key,
                     bool required, std::set<std::string>& files)
{
    if (const nlohmann::json* f =
            c.field(obj, path, key, study::Kind::string, "a text file in the study folder", required)) {
        files.insert(f->get<std::string>());
    }
}

} // namespace clicker::phases
