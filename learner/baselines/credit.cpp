#include "learner/baselines/credit.hpp"

#include <algorithm>
#include <stdexcept>

namespace clicker::learner::baselines {

void validate(const UniformDelay& delay)
{
    if (!(delay.lower >= 0.0 && delay.lower < delay.upper))
        throw std::invalid_argument("uniform delay: need 0 <= lower < upper");
}

double credit(const UniformDelay& delay, double t_start, double t_end, double t_press)
{
    if (!(t_end >= t_start))
        throw std::invalid_argument("credit: the event ends before it starts");
    const double from = std::max(t_press - t_end, delay.lower);
    const double to = std::min(t_press - t_start, delay.upper);
    if (to <= from)
        return 0.0;
    return (to - from) / (delay.upper - delay.lower);
}

} // namespace clicker::learner::baselines
