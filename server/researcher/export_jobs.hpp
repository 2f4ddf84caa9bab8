#pragma once
// Downloads that may take long (a million-step steps.csv takes seconds):
// the dashboard starts a job, polls its progress, then fetches the file.
// The job writes to a temporary file through the same export code as
// `clicker export` (server/export/study_export.hpp); this class only keeps
// the jobs' state. Thread-safe: the pool writes progress while a poll reads.
//
// A job belongs to the researcher who started it; another researcher's poll
// sees no such job. Finished files are removed when fetched, when the job
// expires (job_lifetime_us after it finished) or with this object.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace clicker::researcher {

inline constexpr std::size_t max_running_export_jobs = 2;
inline constexpr std::int64_t job_lifetime_us = 10LL * 60 * 1000 * 1000;

class ExportJobs {
public:
    ExportJobs() = default;
    ~ExportJobs();
    ExportJobs(const ExportJobs&) = delete;
    ExportJobs& operator=(const ExportJobs&) = delete;

    // A new job's id, or nullopt when max_running_export_jobs are running.
    [[nodiscard]] std::optional<std::string> create(const std::string& researcher, const std::string& file_name,
                                                    std::int64_t now_us);
    void progress(const std::string& id, std::size_t rows_done, std::optional<std::size_t> rows_total);
    // The job's file is complete at `path` (it owns the file from now on).
    void finish(const std::string& id, const std::filesystem::path& path, std::size_t rows, std::int64_t now_us);
    void fail(const std::string& id, const std::string& error, std::int64_t now_us);

    // {"id","file","state":"running"|"done"|"failed","rows_done","rows_total","error"},
    // or nullopt for an unknown job or another researcher's.
    [[nodiscard]] std::optional<nlohmann::json> status(const std::string& id, const std::string& researcher);
    // The finished file's path, handed over to the caller (who removes it),
    // and the job forgotten; nullopt unless the job is this researcher's and done.
    [[nodiscard]] std::optional<std::filesystem::path> take(const std::string& id, const std::string& researcher);
    // Forgets finished jobs older than job_lifetime_us and removes their files.
    void expire(std::int64_t now_us);

private:
    struct Job {
        std::string researcher;
        std::string file;
        std::string state = "running";
        std::size_t rows_done = 0;
        std::optional<std::size_t> rows_total;
        std::string error;
        std::filesystem::path path;
        std::int64_t finished_us = 0;
    };
    std::mutex mutex_;
    std::map<std::string, Job> jobs_;
};

} // namespace clicker::researcher
