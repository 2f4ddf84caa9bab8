// protocol::parse_client_message on any text a WebSocket could carry: it
// never throws, and what it accepts is within the protocol's ranges.
#include "fuzz_check.hpp"
#include "server/protocol/client_message.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

using namespace clicker::protocol;

namespace {

constexpr std::int64_t max_counter = (std::int64_t{1} << 53) - 1;
bool counter(std::int64_t v) { return v >= 0 && v <= max_counter; }
bool page_time(double t) { return std::isfinite(t) && t >= 0.0; }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ClientMessage m = parse_client_message(text);
    if (const auto* f = std::get_if<FeedbackMessage>(&m)) {
        FUZZ_CHECK(counter(f->seq) && counter(f->step) && (f->value == 1 || f->value == -1));
        FUZZ_CHECK(page_time(f->client_time_ms));
    } else if (const auto* s = std::get_if<SuggestMessage>(&m)) {
        FUZZ_CHECK(counter(s->seq) && counter(s->step) && s->action.size() <= 16 && page_time(s->client_time_ms));
    } else if (const auto* r = std::get_if<RenderedMessage>(&m)) {
        FUZZ_CHECK(counter(r->step) && page_time(r->frame_time_ms) && page_time(r->drawn_ms));
    } else if (const auto* p = std::get_if<PongMessage>(&m)) {
        FUZZ_CHECK(counter(p->id) && page_time(p->client_time_ms));
    } else if (const auto* e = std::get_if<ParseError>(&m)) {
        FUZZ_CHECK(!e->reason.empty());
    }
    return 0;
}
