// The landing URL's query string (participants::parse_query, url_decode):
// never throws, and encoding then decoding gives back any byte string.
#include "fuzz_check.hpp"
#include "server/participants/query_string.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

using namespace clicker::participants;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto params = parse_query(text);
    for (const auto& [key, value] : params) {
        FUZZ_CHECK(key.size() <= text.size() && value.size() <= text.size());
    }
    const auto decoded = url_decode(url_encode(text));
    FUZZ_CHECK(decoded.has_value() && *decoded == text);
    return 0;
}
