#include "server/study/checker.hpp"

#include "server/study/unknown_keys.hpp"

namespace clicker::study {

std::vector<StudyError> Checker::unknown_keys() const
{
    std::vector<StudyError> out;
    for (const auto& [path, keys] : keys_) {
        for (const auto& key : keys.present) {
            if (!keys.looked_up.count(key) && !is_comment_key(key)) {
                out.push_back({path + "/" + key, unknown_key_message(key, keys.looked_up)});
            }
        }
    }
    return out;
}

} // namespace clicker::study
