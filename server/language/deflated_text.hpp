#pragma once
// Text kept compressed in memory (zlib): a dog's model between its blocks is
// ~5x smaller deflated (57 KB of JSON -> 11 KB), and it waits out every
// other phase of its participant, so at 2,000 live participants this is
// tens of megabytes. Inflating gives the same bytes back.

#include <cstddef>
#include <string>
#include <string_view>

namespace clicker::language {

struct DeflatedText {
    std::string bytes;     // zlib stream
    std::size_t size = 0;  // of the text
};

// Throws std::runtime_error if zlib fails (out of memory).
[[nodiscard]] DeflatedText deflate_text(std::string_view text);
// Throws std::runtime_error for bytes that do not inflate to `size` bytes.
[[nodiscard]] std::string inflate_text(const DeflatedText& deflated);

} // namespace clicker::language
