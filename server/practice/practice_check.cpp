#include "server/practice/practice_check.hpp"

#include "server/practice/practice_block.hpp"

namespace clicker::practice {

using nlohmann::json;

void check_practice_phase(const std::string& phase_type, const json& params, const std::string& path,
                          study::Checker& c, std::set<std::string>& text_files)
{
    c.field(params, path, "title", study::Kind::string, "the page title");
    if (const json* intro = c.field(params, path, "intro", study::Kind::string, "a text file in the study folder", false)) {
        text_files.insert(intro->get<std::string>());
    }
    const json* block = c.field(params, path, "block", study::Kind::object, "the practice block object");
    const auto kind = practice_kind(phase_type);
    if (!block || !kind) {
        return;
    }
    auto parsed = parse_practice_block(*kind, *block, path + "/block");
    for (auto& e : parsed.errors) {
        c.fail(std::move(e.path), std::move(e.message));
    }
    if (parsed.block) {
        for (const auto& f : {parsed.block->passed_text, parsed.block->retry_text}) {
            if (!f.empty()) {
                text_files.insert(f);
            }
        }
    }
}

} // namespace clicker::practice
