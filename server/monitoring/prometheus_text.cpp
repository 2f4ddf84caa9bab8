#include "server/monitoring/prometheus_text.hpp"

#include <cmath>
#include <cstdio>

namespace clicker::monitoring {

namespace {

std::string number(double v)
{
    if (std::isnan(v)) {
        return "NaN";
    }
    if (std::isinf(v)) {
        return v > 0 ? "+Inf" : "-Inf";
    }
    char text[40];
    std::snprintf(text, sizeof text, "%.15g", v);
    return text;
}

} // namespace

std::string PrometheusText::quoted(const std::string& value)
{
    std::string out = "\"";
    for (const char c : value) {
        if (c == '\\' || c == '"') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else {
            out += c;
        }
    }
    return out + "\"";
}

void PrometheusText::header(const std::string& name, const std::string& help, const char* type)
{
    text_ += "# HELP " + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
}

void PrometheusText::counter(const std::string& name, const std::string& help, double value)
{
    header(name, help, "counter");
    text_ += name + " " + number(value) + "\n";
}

void PrometheusText::gauge(const std::string& name, const std::string& help, double value, const std::string& labels)
{
    header(name, help, "gauge");
    text_ += name + (labels.empty() ? "" : "{" + labels + "}") + " " + number(value) + "\n";
}

void PrometheusText::gauges(const std::string& name, const std::string& help,
                            const std::vector<std::pair<std::string, double>>& samples)
{
    header(name, help, "gauge");
    for (const auto& [labels, value] : samples) {
        text_ += name + "{" + labels + "} " + number(value) + "\n";
    }
}

void PrometheusText::histogram(const std::string& name, const std::string& help, const Histogram& h)
{
    header(name, help, "histogram");
    std::uint64_t cumulative = 0;
    for (std::size_t i = 0; i < h.upper_bounds.size(); ++i) {
        cumulative += i < h.counts.size() ? h.counts[i] : 0;
        text_ += name + "_bucket{le=\"" + number(h.upper_bounds[i]) + "\"} " + std::to_string(cumulative) + "\n";
    }
    text_ += name + "_bucket{le=\"+Inf\"} " + std::to_string(h.count) + "\n";
    text_ += name + "_sum " + number(h.sum) + "\n";
    text_ += name + "_count " + std::to_string(h.count) + "\n";
}

} // namespace clicker::monitoring
