#include "server/language/deflated_text.hpp"

#include <zlib.h>

#include <stdexcept>

namespace clicker::language {

namespace {

// Level 3: ~5x on model JSON in ~0.7 ms for 57 KB; higher levels gain a few
// percent for twice the time.
constexpr int level = 3;

} // namespace

DeflatedText deflate_text(std::string_view text)
{
    DeflatedText out;
    out.size = text.size();
    uLongf length = compressBound(static_cast<uLong>(text.size()));
    out.bytes.resize(length);
    const int rc = compress2(reinterpret_cast<Bytef*>(out.bytes.data()), &length,
                             reinterpret_cast<const Bytef*>(text.data()), static_cast<uLong>(text.size()), level);
    if (rc != Z_OK) {
        throw std::runtime_error("deflate failed (zlib error " + std::to_string(rc) + ")");
    }
    out.bytes.resize(length);
    out.bytes.shrink_to_fit(); // the bound is larger than the result, and this is kept
    return out;
}

std::string inflate_text(const DeflatedText& deflated)
{
    std::string text(deflated.size, '\0');
    uLongf length = static_cast<uLongf>(deflated.size);
    const int rc = uncompress(reinterpret_cast<Bytef*>(text.data()), &length,
                              reinterpret_cast<const Bytef*>(deflated.bytes.data()),
                              static_cast<uLong>(deflated.bytes.size()));
    if (rc != Z_OK || length != deflated.size) {
        throw std::runtime_error("inflate failed (zlib error " + std::to_string(rc) + ")");
    }
    return text;
}

} // namespace clicker::language
