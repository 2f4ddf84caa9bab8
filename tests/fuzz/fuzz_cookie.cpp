// The Cookie header (web::cookie_value): never throws, and a value it
// returns is a valid RFC 6265 cookie-octet string that occurs in the header.
#include "fuzz_check.hpp"
#include "server/http/cookies.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view header(reinterpret_cast<const char*>(data), size);
    for (const std::string_view name : {clicker::web::participant_cookie, std::string_view("clicker_researcher")}) {
        const auto value = clicker::web::cookie_value(header, name);
        if (!value) {
            continue;
        }
        FUZZ_CHECK(header.find(*value) != std::string_view::npos);
        for (const char ch : *value) {
            const auto c = static_cast<unsigned char>(ch);
            FUZZ_CHECK(c >= 0x21 && c <= 0x7e && c != '"' && c != ',' && c != ';' && c != '\\');
        }
    }
    return 0;
}
