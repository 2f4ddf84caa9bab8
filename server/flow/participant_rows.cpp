#include "server/flow/participant_rows.hpp"

#include "server/auth/random_token.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <spdlog/spdlog.h>

#include <map>

namespace clicker::flow::rows {

namespace {

void bind_text(SQLite::Statement& st, int i, const std::string& v)
{
    if (v.empty()) {
        st.bind(i);
    } else {
        st.bind(i, v);
    }
}

} // namespace

void write(SQLite::Database& db, const NewParticipant& row)
{
    SQLite::Statement st(db, "INSERT INTO participants (participant_id, token, study, source, seed, status, created_us, "
                             "last_active_us, preview_cell) VALUES (?,?,?,?,?,'started',?,?,?)");
    st.bind(1, row.participant_id);
    st.bind(2, row.token_digest);
    st.bind(3, row.study);
    st.bind(4, row.source);
    st.bind(5, static_cast<std::int64_t>(row.seed));
    st.bind(6, row.created_us);
    st.bind(7, row.created_us);
    if (row.preview_cell >= 0) {
        st.bind(8, row.preview_cell);
    } else {
        st.bind(8);
    }
    st.exec();
    if (row.external_id.empty()) {
        return;
    }
    SQLite::Statement ex(db, "INSERT INTO external_ids (study, source, external_id, participant_id, study_ref, "
                             "session_ref, return_to) VALUES (?,?,?,?,?,?,?)");
    ex.bind(1, row.study);
    ex.bind(2, row.source);
    ex.bind(3, row.external_id);
    ex.bind(4, row.participant_id);
    bind_text(ex, 5, row.study_ref);
    bind_text(ex, 6, row.session_ref);
    bind_text(ex, 7, row.return_to);
    ex.exec();
}

void write(SQLite::Database& db, const Progress& row)
{
    SQLite::Statement st(db, "UPDATE participants SET status = ?, current_phase = ?, attempt = ?, last_active_us = ?, "
                             "finished_us = CASE WHEN ? THEN ? ELSE finished_us END WHERE participant_id = ?");
    st.bind(1, row.status);
    st.bind(2, row.current_phase);
    st.bind(3, row.attempt);
    st.bind(4, row.now_us);
    st.bind(5, row.finished ? 1 : 0);
    st.bind(6, row.now_us);
    st.bind(7, row.participant_id);
    st.exec();
}

void write(SQLite::Database& db, const Assignment& row)
{
    SQLite::Statement st(db, "UPDATE participants SET cell = ?, cell_label = ?, flow = ?, assigned_us = ? "
                             "WHERE participant_id = ?");
    st.bind(1, row.cell);
    st.bind(2, row.cell_label);
    st.bind(3, row.flow);
    st.bind(4, row.assigned_us);
    st.bind(5, row.participant_id);
    st.exec();
}

void write(SQLite::Database& db, const Restart& row)
{
    SQLite::Statement st(db, "UPDATE external_ids SET starts = starts + 1 WHERE participant_id = ?");
    st.bind(1, row.participant_id);
    st.exec();
}

void write(SQLite::Database& db, const TokenChange& row)
{
    SQLite::Statement st(db, "UPDATE participants SET token = ? WHERE participant_id = ?");
    st.bind(1, row.token_digest);
    st.bind(2, row.participant_id);
    st.exec();
}

void write(SQLite::Database& db, const PhaseResult& row)
{
    SQLite::Statement st(db, "INSERT INTO phase_results (participant_id, phase_index, attempt, phase_id, phase_type, "
                             "outcome, result, time_on_page_ms, submitted_us) VALUES (?,?,?,?,?,?,?,?,?)");
    st.bind(1, row.participant_id);
    st.bind(2, row.phase_index);
    st.bind(3, row.attempt);
    st.bind(4, row.phase_id);
    st.bind(5, row.phase_type);
    st.bind(6, row.outcome);
    st.bind(7, row.result.dump());
    if (row.result.contains("time_on_page_ms")) {
        st.bind(8, row.result["time_on_page_ms"].get<std::int64_t>());
    } else {
        st.bind(8);
    }
    st.bind(9, row.submitted_us);
    st.exec();
}

void write(SQLite::Database& db, const Event& row)
{
    SQLite::Statement st(db, "INSERT INTO flow_events (participant_id, at_us, event, phase_index, detail) "
                             "VALUES (?,?,?,?,?)");
    st.bind(1, row.participant_id);
    st.bind(2, row.at_us);
    st.bind(3, row.event);
    st.bind(4, row.phase_index);
    st.bind(5, row.detail.dump());
    st.exec();
}

void write(SQLite::Database& db, const Pastes& row)
{
    SQLite::Statement st(db, "INSERT OR IGNORE INTO paste_events (participant_id, phase_index, item_id, seq, "
                             "client_time_ms, length) VALUES (?,?,?,?,?,?)");
    int seq = 0;
    for (const auto& e : row.events) {
        st.reset();
        st.bind(1, row.participant_id);
        st.bind(2, row.phase_index);
        st.bind(3, e.value("item", ""));
        st.bind(4, seq++);
        st.bind(5, e.value("t", 0.0));
        st.bind(6, e.value("length", 0));
        st.exec();
    }
}

void write(SQLite::Database& db, const Bonuses& row)
{
    SQLite::Statement st(db, "INSERT OR REPLACE INTO bonuses (participant_id, rule_id, metric, value, threshold, "
                             "eligible, amount, currency, reason, evaluated_us) VALUES (?,?,?,?,?,?,?,?,?,?)");
    for (const auto& b : row.bonuses) {
        st.reset();
        st.clearBindings();
        st.bind(1, row.participant_id);
        st.bind(2, b.rule_id);
        st.bind(3, b.metric);
        if (b.value) {
            st.bind(4, *b.value);
        } else {
            st.bind(4);
        }
        st.bind(5, b.threshold);
        st.bind(6, b.eligible ? 1 : 0);
        st.bind(7, b.amount);
        st.bind(8, b.currency);
        st.bind(9, b.reason);
        st.bind(10, row.evaluated_us);
        st.exec();
    }
}

namespace {

constexpr const char* participant_columns =
    "SELECT p.participant_id, p.token, p.source, p.seed, p.status, p.cell, p.current_phase, p.attempt, "
    "p.last_active_us, e.external_id, e.study_ref, e.session_ref, e.return_to, p.preview_cell "
    "FROM participants p LEFT JOIN external_ids e ON e.participant_id = p.participant_id ";

std::shared_ptr<Participant> participant_of(SQLite::Statement& q)
{
    auto text = [&q](int column) { return q.getColumn(column).isNull() ? std::string() : q.getColumn(column).getString(); };
    auto p = std::make_shared<Participant>();
    p->id = q.getColumn(0).getString();
    p->token_digest = q.getColumn(1).getString();
    p->source = q.getColumn(2).getString();
    p->seed = static_cast<std::uint64_t>(q.getColumn(3).getInt64());
    const std::string status = q.getColumn(4).getString();
    p->status = parse_status(status).value_or(Status::started);
    if (!parse_status(status)) {
        spdlog::warn("participant {} has the unknown status '{}'; read as started", p->id, status);
    }
    p->cell = q.getColumn(5).isNull() ? -1 : q.getColumn(5).getInt();
    p->current = q.getColumn(6).getInt();
    p->attempt = q.getColumn(7).getInt();
    p->last_active_us = q.getColumn(8).getInt64();
    p->external_id = text(9);
    p->study_ref = text(10);
    p->session_ref = text(11);
    p->return_to = text(12);
    p->preview_cell = q.getColumn(13).isNull() ? -1 : q.getColumn(13).getInt();
    p->persisted = true;
    return p;
}

// Their accepted phases and stored results.
void read_results(SQLite::Database& db, std::vector<std::shared_ptr<Participant>>& ps)
{
    SQLite::Statement r(db, "SELECT phase_index, attempt, outcome, result FROM phase_results WHERE participant_id = ? "
                            "ORDER BY phase_index, attempt");
    for (auto& p : ps) {
        r.reset();
        r.bind(1, p->id);
        while (r.executeStep()) {
            const int index = r.getColumn(0).getInt();
            p->accepted[{index, r.getColumn(1).getInt()}] =
                study::parse_phase_outcome(r.getColumn(2).getString()).value_or(study::PhaseOutcome::next);
            const nlohmann::json result = nlohmann::json::parse(r.getColumn(3).getString(), nullptr, false);
            p->summary_numbers[index] = summary_numbers_of(result);
        }
    }
}

std::vector<std::shared_ptr<Participant>> read_where(SQLite::Database& db, const std::string& where,
                                                     const std::vector<std::string>& values)
{
    SQLite::Statement q(db, std::string(participant_columns) + where);
    for (std::size_t i = 0; i < values.size(); ++i) {
        q.bind(static_cast<int>(i) + 1, values[i]);
    }
    std::vector<std::shared_ptr<Participant>> out;
    while (q.executeStep()) {
        out.push_back(participant_of(q));
    }
    read_results(db, out);
    return out;
}

} // namespace

std::vector<std::shared_ptr<Participant>> read_active(SQLite::Database& db, const std::string& study)
{
    return read_where(db, "WHERE p.study = ? AND p.status = 'active'", {study});
}

std::vector<std::shared_ptr<Participant>> read_named(SQLite::Database& db, const std::string& study,
                                                     const Lookup& lookup)
{
    std::vector<std::shared_ptr<Participant>> out;
    if (!lookup.token_digest.empty()) {
        out = read_where(db, "WHERE p.study = ? AND p.token = ?", {study, lookup.token_digest});
    }
    if (!lookup.external_id.empty()) {
        auto more = read_where(db, "WHERE p.study = ? AND e.source = ? AND e.external_id = ?",
                               {study, lookup.source, lookup.external_id});
        out.insert(out.end(), more.begin(), more.end());
    }
    return out;
}

std::vector<int> read_cell_fill(SQLite::Database& db, const std::string& study, std::size_t cells)
{
    std::vector<int> fill(cells, 0);
    SQLite::Statement q(db, "SELECT cell, COUNT(*) FROM participants WHERE study = ? AND cell IS NOT NULL AND "
                            "status IN ('completed', 'active') AND preview_cell IS NULL GROUP BY cell");
    q.bind(1, study);
    while (q.executeStep()) {
        const int cell = q.getColumn(0).getInt();
        if (cell >= 0 && static_cast<std::size_t>(cell) < cells) {
            fill[static_cast<std::size_t>(cell)] = q.getColumn(1).getInt();
        }
    }
    return fill;
}

std::vector<TokenChange> tokens_to_digest(SQLite::Database& db)
{
    // A cookie is 32 hex digits; its digest 64.
    std::vector<TokenChange> out;
    SQLite::Statement q(db, "SELECT participant_id, token FROM participants WHERE length(token) = 32");
    while (q.executeStep()) {
        out.push_back({q.getColumn(0).getString(), auth::token_digest(q.getColumn(1).getString())});
    }
    return out;
}

} // namespace clicker::flow::rows
