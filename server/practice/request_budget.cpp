#include "server/practice/request_budget.hpp"

#include <algorithm>

namespace clicker::practice {

RequestBudget::RequestBudget(double rate_per_second, double burst) : rate_(rate_per_second), burst_(burst), tokens_(burst) {}

bool RequestBudget::take(std::int64_t now_us)
{
    if (started_ && now_us > last_us_) {
        tokens_ = std::min(burst_, tokens_ + rate_ * static_cast<double>(now_us - last_us_) / 1e6);
    }
    if (!started_ || now_us > last_us_) {
        last_us_ = now_us;
    }
    started_ = true;
    if (tokens_ < 1.0) {
        return false;
    }
    tokens_ -= 1.0;
    return true;
}

} // namespace clicker::practice
