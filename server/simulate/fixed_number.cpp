#include "server/simulate/fixed_number.hpp"

#include <cstdio>

namespace clicker::simulate {

std::string fixed_number(double v, int decimals)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::string fixed_number(const std::optional<double>& v, int decimals) { return v ? fixed_number(*v, decimals) : "-"; }

} // namespace clicker::simulate
