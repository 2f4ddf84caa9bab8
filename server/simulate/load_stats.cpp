#include "server/simulate/load_stats.hpp"

#include <algorithm>
#include <cmath>

namespace clicker::simulate {

Percentiles percentiles_of(std::vector<double>& samples)
{
    Percentiles p;
    p.count = samples.size();
    if (samples.empty()) {
        return p;
    }
    std::sort(samples.begin(), samples.end());
    const auto rank = [&](double q) {
        // Nearest rank: the smallest sample with at least q of all samples at or below it.
        const auto n = static_cast<double>(samples.size());
        const auto at = static_cast<std::size_t>(std::max(1.0, std::ceil(q * n))) - 1;
        return samples[std::min(at, samples.size() - 1)];
    };
    p.p50 = rank(0.50);
    p.p95 = rank(0.95);
    p.p99 = rank(0.99);
    p.max = samples.back();
    return p;
}

void LoadStats::add_request(double latency_ms)
{
    const std::lock_guard lock(mutex_);
    latency_ms_.push_back(latency_ms);
}

void LoadStats::add_block_steps(const std::vector<double>& offsets_ms)
{
    if (offsets_ms.empty()) {
        return;
    }
    const double on_time = *std::min_element(offsets_ms.begin(), offsets_ms.end());
    const std::lock_guard lock(mutex_);
    for (const double o : offsets_ms) {
        lateness_ms_.push_back(o - on_time);
    }
}

void LoadStats::add_failure(const std::string& kind)
{
    const std::lock_guard lock(mutex_);
    ++failures_[kind];
}

LoadReport LoadStats::report() const
{
    LoadReport r;
    std::vector<double> latency;
    std::vector<double> lateness;
    {
        const std::lock_guard lock(mutex_);
        latency = latency_ms_;
        lateness = lateness_ms_;
        r.failures = failures_;
    }
    r.requests = static_cast<std::int64_t>(latency.size());
    r.http_latency_ms = percentiles_of(latency);
    r.step_lateness_ms = percentiles_of(lateness);
    r.ws_received = ws_received_.load();
    r.ws_sent = ws_sent_.load();
    r.ws_connections = ws_connections_.load();
    r.ws_reconnects = ws_reconnects_.load();
    return r;
}

} // namespace clicker::simulate
