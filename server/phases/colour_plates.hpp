#pragma once
// Procedural pseudo-isochromatic plates (no scanned Ishihara plates): the
// server draws each plate's digit, palette and dot-layout seed from the
// phase seed, keeps the answer, and lays out the dots itself; the page only
// draws the dots it is sent. One control plate (a luminance contrast everyone can read) and
// red-green plates whose figure and ground differ in hue along the red-green
// axis at matched lightness, with lightness jitter so brightness is no cue.
// Plus one swatch per task colour to name. Screening, not a diagnosis.

#include <nlohmann/json.hpp>

#include <cstdint>

namespace clicker::phases {

// The plates and swatches as stored (with answers) for a colour_vision phase.
[[nodiscard]] nlohmann::json generate_plates(std::uint64_t seed, int red_green_plates, const nlohmann::json& task_colours);

// What the page gets: each plate as coloured dots (id, kind, choices, size,
// colours, dots as [x, y, r, colour index]) with no digit, answer, palette
// or layout seed, so the answer is only in what a participant sees; the
// swatches without their answers. The pass decision is made on the server.
[[nodiscard]] nlohmann::json public_plates(const nlohmann::json& plates);

} // namespace clicker::phases
