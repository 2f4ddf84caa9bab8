#pragma once
// Whether a request comes from a page of this server's own origin. Browsers
// send Origin with every WebSocket handshake and every cross-site POST; a
// client that sends none (curl, the load generator, an old browser's
// same-origin fetch) is not a page of another site.

#include "server/http/request.hpp"

namespace clicker::web {

// True when the request has no Origin header, or its Origin is
// http(s)://<the Host it asked for>.
[[nodiscard]] bool same_origin(const Request& request);

} // namespace clicker::web
