#pragma once
// Prepared statements kept by the writer from one job to the next. Every
// step, render, press and clock sample is one INSERT, and parsing its SQL
// again for every row was about a seventh of a simulated study's CPU.
//
// A job writes `Prepared s(db, "INSERT ...")` where it would have written
// `SQLite::Statement s(db, ...)`. While the writer runs jobs it installs its
// cache for the running thread (StatementCacheScope), and Prepared reuses
// the statement for that SQL text; anywhere else (or if the same text is
// already in use by an enclosing Prepared) it prepares a statement of its
// own, so a job behaves the same with or without the cache.

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>

namespace clicker::storage {

class StatementCache {
public:
    explicit StatementCache(const SQLite::Database& db) : db_(db) {}

private:
    friend class Prepared;
    struct Entry {
        std::unique_ptr<SQLite::Statement> statement;
        bool in_use = false;
    };
    const SQLite::Database& db_;
    std::unordered_map<std::string, Entry> entries_;
};

// Makes `cache` the one Prepared uses on this thread until destroyed.
class StatementCacheScope {
public:
    explicit StatementCacheScope(StatementCache& cache);
    ~StatementCacheScope();
    StatementCacheScope(const StatementCacheScope&) = delete;
    StatementCacheScope& operator=(const StatementCacheScope&) = delete;

private:
    StatementCache* previous_;
};

class Prepared {
public:
    Prepared(const SQLite::Database& db, const char* sql);
    // A cached statement is reset and its bindings cleared for the next job.
    ~Prepared();
    Prepared(const Prepared&) = delete;
    Prepared& operator=(const Prepared&) = delete;

    SQLite::Statement& operator*() noexcept { return *statement_; }
    SQLite::Statement* operator->() noexcept { return statement_; }

private:
    StatementCache::Entry* entry_ = nullptr; // set when the statement is the cache's
    std::optional<SQLite::Statement> own_;
    SQLite::Statement* statement_ = nullptr;
};

} // namespace clicker::storage
