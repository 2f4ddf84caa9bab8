#include "server/storage/prepared_statement.hpp"

namespace clicker::storage {

namespace {
thread_local StatementCache* current_cache = nullptr;
} // namespace

StatementCacheScope::StatementCacheScope(StatementCache& cache) : previous_(current_cache) { current_cache = &cache; }

StatementCacheScope::~StatementCacheScope() { current_cache = previous_; }

Prepared::Prepared(const SQLite::Database& db, const char* sql)
{
    StatementCache* cache = current_cache;
    if (cache && &cache->db_ == &db) {
        auto& entry = cache->entries_[sql];
        if (!entry.statement) {
            entry.statement = std::make_unique<SQLite::Statement>(db, sql);
        }
        if (!entry.in_use) {
            entry.in_use = true;
            entry_ = &entry;
            statement_ = entry.statement.get();
            return;
        }
    }
    own_.emplace(db, sql);
    statement_ = &*own_;
}

Prepared::~Prepared()
{
    if (entry_) {
        (void)statement_->tryReset();
        try {
            statement_->clearBindings();
        } catch (const std::exception&) {
            // clearBindings fails only on a misuse SQLite reports at the next bind anyway.
        }
        entry_->in_use = false;
    }
}

} // namespace clicker::storage
