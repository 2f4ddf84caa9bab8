#include "server/study/rich_text.hpp"

#include <sstream>

namespace clicker::study {

namespace {

using nlohmann::json;

json parse_inline(std::string_view s)
{
    json runs = json::array();
    std::string plain;
    auto flush = [&] {
        if (!plain.empty()) {
            runs.push_back({{"text", plain}, {"style", "plain"}});
            plain.clear();
        }
    };
    std::size_t i = 0;
    while (i < s.size()) {
        const bool strong = s.substr(i, 2) == "**";
        if (strong || s[i] == '*') {
            const std::string_view mark = strong ? "**" : "*";
            const auto end = s.find(mark, i + mark.size());
            if (end != std::string_view::npos && end > i + mark.size()) {
                flush();
                runs.push_back({{"text", std::string(s.substr(i + mark.size(), end - i - mark.size()))},
                                {"style", strong ? "strong" : "em"}});
                i = end + mark.size();
                continue;
            }
        }
        plain += s[i++];
    }
    flush();
    return runs;
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
        s.remove_suffix(1);
    }
    return s;
}

bool numbered(std::string_view line, std::size_t& after)
{
    std::size_t i = 0;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') {
        ++i;
    }
    if (i == 0 || i + 1 >= line.size() || line[i] != '.' || line[i + 1] != ' ') {
        return false;
    }
    after = i + 2;
    return true;
}

} // namespace

json parse_rich_text(std::string_view text)
{
    json nodes = json::array();
    std::string paragraph;
    json list;
    std::string list_kind;
    auto end_paragraph = [&] {
        if (!paragraph.empty()) {
            nodes.push_back({{"kind", "p"}, {"inline", parse_inline(paragraph)}});
            paragraph.clear();
        }
    };
    auto end_list = [&] {
        if (!list_kind.empty()) {
            nodes.push_back({{"kind", list_kind}, {"items", list}});
            list_kind.clear();
            list = json();
        }
    };
    std::istringstream in{std::string(text)};
    std::string raw;
    while (std::getline(in, raw)) {
        const std::string_view line = trim(raw);
        std::size_t after = 0;
        if (line.empty()) {
            end_paragraph();
            end_list();
        } else if (line.rfind("## ", 0) == 0 || line.rfind("# ", 0) == 0) {
            end_paragraph();
            end_list();
            const bool h2 = line[1] == '#';
            nodes.push_back({{"kind", h2 ? "h2" : "h1"}, {"inline", parse_inline(line.substr(h2 ? 3 : 2))}});
        } else if (line.rfind("![", 0) == 0 && line.back() == ')' && line.find("](") != std::string_view::npos) {
            end_paragraph();
            end_list();
            const auto mid = line.find("](");
            nodes.push_back({{"kind", "img"},
                             {"alt", std::string(line.substr(2, mid - 2))},
                             {"src", std::string(line.substr(mid + 2, line.size() - mid - 3))}});
        } else if (line.rfind("- ", 0) == 0 || numbered(line, after)) {
            end_paragraph();
            const std::string kind = line.rfind("- ", 0) == 0 ? "ul" : "ol";
            if (list_kind != kind) {
                end_list();
                list_kind = kind;
                list = json::array();
            }
            list.push_back(parse_inline(line.substr(kind == "ul" ? 2 : after)));
        } else {
            end_list();
            if (!paragraph.empty()) {
                paragraph += ' ';
            }
            paragraph += line;
        }
    }
    end_paragraph();
    end_list();
    return nodes;
}

std::vector<std::string> rich_text_images(const json& nodes)
{
    std::vector<std::string> out;
    for (const auto& n : nodes) {
        if (n.value("kind", "") == "img") {
            out.push_back(n.value("src", ""));
        }
    }
    return out;
}

bool is_valid_utf8(std::string_view text)
{
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char b = byte(i);
        std::size_t length = 0;
        char32_t min = 0;
        if (b < 0x80) {
            ++i;
            continue;
        }
        if (b >= 0xC2 && b <= 0xDF) {
            length = 2;
            min = 0x80;
        } else if (b >= 0xE0 && b <= 0xEF) {
            length = 3;
            min = 0x800;
        } else if (b >= 0xF0 && b <= 0xF4) {
            length = 4;
            min = 0x10000;
        } else {
            return false;
        }
        if (i + length > text.size()) {
            return false;
        }
        char32_t cp = b & (0x7F >> length);
        for (std::size_t k = 1; k < length; ++k) {
            if ((byte(i + k) & 0xC0) != 0x80) {
                return false;
            }
            cp = (cp << 6) | (byte(i + k) & 0x3F);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) {
            return false;
        }
        i += length;
    }
    return true;
}

} // namespace clicker::study
