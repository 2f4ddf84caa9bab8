#pragma once
// A simulated participant with normal colour vision reading a colour plate
// from the dots the page gets (phases::public_plates), as a person reads the
// picture: the dots fall into two hue groups (lightness is jittered, hue is
// not), and the digit is the one whose shape one group fills best. The
// digits' shapes are the font the plates are drawn from (phases/plate_digits).

#include <nlohmann/json.hpp>

#include <optional>

namespace clicker::phases {

// The digit the plate shows, or nullopt when no digit's shape fits.
[[nodiscard]] std::optional<int> read_plate(const nlohmann::json& plate);

} // namespace clicker::phases
