#include "server/researcher/export_jobs.hpp"

#include "server/auth/random_token.hpp"

#include <system_error>

namespace clicker::researcher {

ExportJobs::~ExportJobs()
{
    for (const auto& [id, job] : jobs_) {
        if (!job.path.empty()) {
            std::error_code ec;
            std::filesystem::remove(job.path, ec);
        }
    }
}

std::optional<std::string> ExportJobs::create(const std::string& researcher, const std::string& file_name,
                                              std::int64_t now_us)
{
    expire(now_us);
    std::lock_guard lock(mutex_);
    std::size_t running = 0;
    for (const auto& [id, job] : jobs_) {
        running += job.state == "running" ? 1 : 0;
    }
    if (running >= max_running_export_jobs) {
        return std::nullopt;
    }
    // Random, so a job id says nothing and cannot be guessed.
    std::string id = auth::random_token();
    Job job;
    job.researcher = researcher;
    job.file = file_name;
    jobs_.emplace(id, std::move(job));
    return id;
}

void ExportJobs::progress(const std::string& id, std::size_t rows_done, std::optional<std::size_t> rows_total)
{
    std::lock_guard lock(mutex_);
    const auto it = jobs_.find(id);
    if (it != jobs_.end()) {
        it->second.rows_done = rows_done;
        it->second.rows_total = rows_total;
    }
}

void ExportJobs::finish(const std::string& id, const std::filesystem::path& path, std::size_t rows, std::int64_t now_us)
{
    std::lock_guard lock(mutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) {
        std::error_code ec;
        std::filesystem::remove(path, ec);
        return;
    }
    it->second.state = "done";
    it->second.rows_done = rows;
    it->second.rows_total = rows;
    it->second.path = path;
    it->second.finished_us = now_us;
}

void ExportJobs::fail(const std::string& id, const std::string& error, std::int64_t now_us)
{
    std::lock_guard lock(mutex_);
    const auto it = jobs_.find(id);
    if (it != jobs_.end()) {
        it->second.state = "failed";
        it->second.error = error;
        it->second.finished_us = now_us;
    }
}

std::optional<nlohmann::json> ExportJobs::status(const std::string& id, const std::string& researcher)
{
    std::lock_guard lock(mutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end() || it->second.researcher != researcher) {
        return std::nullopt;
    }
    const Job& j = it->second;
    return nlohmann::json{{"id", id},
                          {"file", j.file},
                          {"state", j.state},
                          {"rows_done", j.rows_done},
                          {"rows_total", j.rows_total ? nlohmann::json(*j.rows_total) : nlohmann::json(nullptr)},
                          {"error", j.error}};
}

std::optional<std::filesystem::path> ExportJobs::take(const std::string& id, const std::string& researcher)
{
    std::lock_guard lock(mutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end() || it->second.researcher != researcher || it->second.state != "done") {
        return std::nullopt;
    }
    std::filesystem::path path = it->second.path;
    jobs_.erase(it);
    return path;
}

void ExportJobs::expire(std::int64_t now_us)
{
    std::lock_guard lock(mutex_);
    for (auto it = jobs_.begin(); it != jobs_.end();) {
        const Job& j = it->second;
        if (j.state != "running" && now_us - j.finished_us > job_lifetime_us) {
            if (!j.path.empty()) {
                std::error_code ec;
                std::filesystem::remove(j.path, ec);
            }
            it = jobs_.erase(it);
        } else {
            ++it;
        }
    }
}

} // namespace clicker::researcher
