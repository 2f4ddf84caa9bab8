#pragma once
// Prometheus' text exposition format (version 0.0.4): HELP and TYPE lines,
// then the samples. Histograms are given per bucket; the text has them
// cumulative, with the +Inf bucket equal to the count.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace clicker::monitoring {

struct Histogram {
    std::vector<double> upper_bounds;  // finite bounds, increasing (seconds)
    std::vector<std::uint64_t> counts; // one per bound, plus the last (open) bucket
    double sum = 0.0;
    std::uint64_t count = 0;
};

inline constexpr const char* prometheus_content_type = "text/plain; version=0.0.4; charset=utf-8";

class PrometheusText {
public:
    void counter(const std::string& name, const std::string& help, double value);
    void gauge(const std::string& name, const std::string& help, double value, const std::string& labels = "");
    // One gauge with several labelled samples: {labels, value}, under one HELP and TYPE.
    void gauges(const std::string& name, const std::string& help,
                const std::vector<std::pair<std::string, double>>& samples);
    void histogram(const std::string& name, const std::string& help, const Histogram& h);
    [[nodiscard]] const std::string& text() const { return text_; }

    // A label value with \, " and newlines escaped, in quotes.
    [[nodiscard]] static std::string quoted(const std::string& value);

private:
    void header(const std::string& name, const std::string& help, const char* type);
    std::string text_;
};

} // namespace clicker::monitoring
