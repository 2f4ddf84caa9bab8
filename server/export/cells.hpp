#pragma once
// Cells from optional values: an empty optional is SQL NULL, an empty field.

#include "server/export/csv.hpp"

#include <optional>
#include <string>

namespace clicker::exporting {

inline Cell cell(const std::optional<std::string>& v) { return v ? Cell{*v} : Cell{Null{}}; }
inline Cell cell(const std::optional<std::int64_t>& v) { return v ? Cell{*v} : Cell{Null{}}; }
inline Cell cell(const std::optional<double>& v) { return v ? Cell{*v} : Cell{Null{}}; }
inline Cell cell(const std::optional<std::size_t>& v)
{
    return v ? Cell{static_cast<std::int64_t>(*v)} : Cell{Null{}};
}
inline Cell cell(std::size_t v) { return Cell{static_cast<std::int64_t>(v)}; }
inline Cell cell(bool v) { return Cell{std::int64_t{v ? 1 : 0}}; }

} // namespace clicker::exporting
