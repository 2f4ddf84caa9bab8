#pragma once
// Procedural pseudo-isochromatic plates (no scanned Ishihara plates): the
// server draws each plate's digit, palette and dot-layout seed from the
// phase seed and keeps the answer; the page draws the dots from the layout
// seed. One control plate (a luminance contrast everyone can read) and
// red-green plates whose figure and ground differ in hue along the red-green
// axis at matched lightness, with lightness jitter so brightness is no cue.
// Plus one swatch per task colour to name. Screening, not a diagnosis.

#include <nlohmann/json.hpp>

#include <cstdint>

namespace clicker::phases {

// The plates and swatches as stored (with answers) for a colour_vision phase.
[[nodiscard]] nlohmann::json generate_plates(std::uint64_t seed, int red_green_plates, const nlohmann::json& task_colours);

// What the page gets: the same without the answer fields (the page needs the
// digit to draw the figure; the pass decision is made on the server).
[[nodiscard]] nlohmann::json public_plates(const nlohmann::json& plates);

} // namespace clicker::phases
