#include "server/study/unknown_keys.hpp"

#include <algorithm>
#include <vector>

namespace clicker::study {

namespace {

// Optimal string alignment distance: insertions, deletions, substitutions
// and transpositions of neighbours each cost 1 ("titel" -> "title" is 1).
std::size_t edits(const std::string& a, const std::string& b)
{
    const std::size_t n = a.size();
    const std::size_t m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
    for (std::size_t i = 0; i <= n; ++i) {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= m; ++j) {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[n][m];
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

} // namespace

std::string unknown_key_message(const std::string& key, const std::set<std::string>& known)
{
    // A short key allows one edit, a longer one two: "id" must not suggest "it".
    const std::size_t allowed = key.size() <= 4 ? 1 : 2;
    std::string best;
    std::size_t best_edits = allowed + 1;
    for (const auto& candidate : known) {
        const std::size_t e = edits(lower(key), lower(candidate));
        if (e < best_edits) {
            best = candidate;
            best_edits = e;
        }
    }
    if (!best.empty()) {
        return "unknown field; did you mean \"" + best + "\"?";
    }
    if (known.empty()) {
        return "unknown field";
    }
    std::string list;
    for (const auto& k : known) {
        list += (list.empty() ? "" : ", ") + k;
    }
    return "unknown field; expected one of " + list;
}

} // namespace clicker::study
