#include "export_fixture.hpp"

#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>

#include <future>
#include <stdexcept>

namespace clicker::testing {

namespace {

const char* const fixture_sql = R"SQL(
INSERT INTO participants (participant_id, token, study, source, seed, status, cell, cell_label, flow, current_phase,
                          attempt, created_us, assigned_us, last_active_us, finished_us) VALUES
 ('p-1', 'tok-secret-1', 'nfs', 'prolific', 1, 'completed', 0, 'fast',
  '{"cell":{"speed":"fast"},"orders":[{"sequence":"blocks","order":[1,0]}]}', 3, 0, 1000000, 1100000, 9000000, 9000000),
 ('p-2', 'tok-secret-2', 'nfs', 'prolific', 2, 'abandoned', 1, '=slow', NULL, 2, 0, 2000000, 2100000, 5000000, NULL),
 ('p-3', 'tok-secret-3', 'other', 'direct', 3, 'completed', 0, 'only', '{"orders":[]}', 5, 0, 100, 200, 900, 1000);

INSERT INTO external_ids (study, source, external_id, participant_id, study_ref, session_ref, return_to, starts) VALUES
 ('nfs', 'prolific', 'PROLIFIC-AAA', 'p-1', 'STUDY-1', 'SESSION-1', NULL, 1),
 ('nfs', 'prolific', 'PROLIFIC-BBB', 'p-2', 'STUDY-1', 'SESSION-2', NULL, 2);

INSERT INTO consents VALUES ('p-1', 'consent-v1', 1, 1050000), ('p-2', 'consent-v1', 1, 2050000);

INSERT INTO phase_results (participant_id, phase_index, attempt, phase_id, phase_type, outcome, result,
                           time_on_page_ms, submitted_us) VALUES
 ('p-1', 0, 0, 'consent', 'consent', 'next', '{}', 1500, 1050000),
 ('p-1', 1, 0, 'background', 'survey', 'next', '{}', 20000, 1200000),
 ('p-1', 2, 0, 'training', 'training', 'next', '{}', NULL, 8900000),
 ('p-2', 0, 0, 'consent', 'consent', 'next', '{}', 1000, 2050000),
 ('p-2', 1, 0, 'background', 'survey', 'next', '{}', 10000, 2100000);

INSERT INTO survey_responses (participant_id, phase_index, item_id, item_type, value, other_text, wording,
                              attention_check, attention_pass) VALUES
 ('p-1', 1, 'age', 'number', '34', NULL, 'Your age in years', 0, NULL),
 ('p-1', 1, 'gender', 'single', '"=woman"', NULL, 'Your gender', 0, NULL),
 ('p-1', 1, 'hobbies', 'multi', '["a","b, c"]', 'knitting, "fast"', 'Your hobbies', 0, NULL),
 ('p-1', 1, 'mood', 'likert', NULL, NULL, 'How do you feel?', 1, 0),
 ('p-2', 1, 'age', 'number', '27.5', NULL, 'Your age in years', 0, NULL),
 ('p-2', 1, 'gender', 'single', '"man"', NULL, 'Your gender', 0, NULL),
 ('p-2', 1, 'mood', 'likert', '4', NULL, 'How do you feel?', 1, 1);

INSERT INTO bonuses VALUES
 ('p-1', 'a-fast', 'steps', 10.0, 5.0, 1, '1.50', 'GBP', 'fast learner', 9000000),
 ('p-1', 'b-extra', 'steps', 10.0, 5.0, 1, '0.25', 'GBP', 'extra', 9000000),
 ('p-1', 'c-none', 'steps', 10.0, 50.0, 0, '0', 'GBP', 'not reached', 9000000);

INSERT INTO flow_events (participant_id, at_us, event, phase_index, detail) VALUES
 ('p-1', 1000000, 'started', 0, '{"source":"prolific"}'),
 ('p-1', 1100000, 'assigned', 0, '{"cell":0}'),
 ('p-1', 9000000, 'finished', 3, '{"outcome":"next","status":"completed"}'),
 ('p-2', 2000000, 'started', 0, '{"source":"prolific"}'),
 ('p-2', 5000000, 'abandoned', 2, '{}');

INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, phase_type, block, seed,
                               protocol_version, created_us, ended_us, stop_reason, passed, summary) VALUES
 ('s-1', 'p-1', 2, 0, 'training',
  '{"environment":"Move to the blue room","learner":{"type":"goal_sabl"},"speed":{"model":"fixed","interval_ms":500},"target_task":"blue"}',
  11, 1, 3000000, 8900000, 'finish_button', NULL, '{}'),
 ('s-2', 'p-2', 2, 0, 'training',
  '{"environment":"Move to the blue room","learner":{"type":"goal_sabl"},"speed":{"model":"entropy"}}',
  12, 1, 4000000, NULL, NULL, NULL, NULL),
 ('s-3', 'p-3', 2, 0, 'tutorial', '{"environment":"Move to the blue room","learner":{"type":"scripted"}}',
  13, 1, 300, 400, 'step_limit', NULL, '{}'),
 ('s-4', 'p-3', 4, 0, 'training', '{"environment":"Move to the blue room","learner":{"type":"tamer"}}',
  14, 1, 500, 600, 'step_limit', NULL, '{}');

INSERT INTO training_steps (session_id, step_index, state_before, action, state_after, entropy, num_applicable,
                            top_probabilities, interval_ms, scheduled_us, sent_us, closed_us, paused_us,
                            credited_value, beliefs, optimal) VALUES
 ('s-1', 0, '17', 'north', '{"agent":[1,2]}', 1.0, 4, '[]', 500, 2999900, 3000000, 3500000, 0, 1, '{"blue":0.5,"green":0.5}', 1),
 ('s-1', 1, '18', 'west', '{"agent":[1,3]}', 0.5, 4, '[]', 2000, 3499000, 3500000, 5500000, 0, -1, '{"blue":0.6,"green":0.4}', 0),
 ('s-1', 2, '19', 'north', '{"agent":[0,3]}', 0.25, 4, '[]', 500, 5500000, 5500000, 6000000, 0, -1, '{"blue":0.4,"green":0.6}', 1),
 ('s-1', 3, '20', 'south', '{"agent":[0,4]}', 0.125, 4, '[]', 2000, 6000000, 6000010, 8000000, 250000, 0, '{"blue":0.7,"green":0.3}', 0),
 ('s-1', 4, '21', 'north', '{"agent":[0,3]}', 0.0, 4, '[]', 500, 8000000, 8000000, 8500000, 0, 1, '{"blue":0.8,"green":0.2}', 1),
 ('s-1', 5, '22', 'east', '{"agent":[1,3]}', 0.0, 4, '[]', 2000, 8500000, 8500000, 8900000, 0, 0, '{"blue":0.9,"green":0.1}', 1),
 ('s-2', 0, '=1+1', '-west', 'line
break, "q"', 0.75, 3, '[]', 1000, 4100000, 4100005, 4600000, 0, 0, '{"blue":0.3,"green":0.7}', NULL),
 ('s-2', 1, '@x', '+east', '', 0.5, 3, '[]', 1500.5, 4600000, 4600000, 6100000, 300000, 0, '{"blue":0.8,"green":0.2}', NULL),
 ('s-3', 0, '1', 'north', '{}', 0.0, 4, '[]', 500, 300, 310, 350, 0, 0, NULL, NULL),
 ('s-4', 0, '1', 'south', '{}', 0.0, 4, '[]', 500, 500, 510, 550, 0, 0, NULL, 0);

INSERT INTO training_feedback (session_id, client_seq, shown_step, credited_step, value, input, client_time_ms,
                               received_us, correct) VALUES
 ('s-1', 0, 0, 0, 1, 'key', 1200.0, 3200000, 1),
 ('s-1', 1, 1, 1, 1, 'key', 1600.0, 3600000, 0),
 ('s-1', 2, 1, 1, -1, 'button', 1700.0, 3700000, 1),
 ('s-1', 3, 2, 2, -1, 'key', 3800.0, 5800000, 0),
 ('s-1', 4, 4, 4, 1, 'key', 6100.0, 8100000, 1),
 ('s-1', 5, 5, 9, 1, 'key', 6900.0, 8950000, NULL);

INSERT INTO training_suggestions (session_id, client_seq, shown_step, credited_step, action, matched, correct, input,
                                  client_time_ms, received_us) VALUES
 ('s-1', 6, 3, 3, 'north', 0, 1, 'key', 4100.0, 6100000),
 ('s-1', 7, 3, 3, 'north', 0, 1, 'key', 4200.0, 6200000);

INSERT INTO training_renders VALUES
 ('s-1', 0, 1019.0, 1020.5, 3030000), ('s-1', 1, 1529.0, 1530.0, 3540000), ('s-1', 3, 4009.0, 4010.0, 6020000),
 ('s-1', 4, 6019.0, 6020.0, 8030000), ('s-1', 5, 6519.0, 6520.25, 8530000), ('s-2', 0, 10.0, 11.0, 4100100);

INSERT INTO training_clock_samples VALUES
 ('s-1', 0, 2900000, 910.0, 2980000, 80000, -1990.0), ('s-1', 1, 4000000, 2010.0, 4020000, 20000, -2000.0),
 ('s-1', 2, 7000000, 5010.0, 7050000, 50000, -1995.5);

INSERT INTO training_pauses VALUES
 ('s-2', 4600000, 4900000, 300000, 'disconnected', 1),
 ('s-1', 6500000, 6750000, 250000, 'hidden', 3);
)SQL";

} // namespace

void write_export_fixture(const std::filesystem::path& file)
{
    storage::Writer writer(file, 16);
    std::promise<std::string> done;
    auto result = done.get_future();
    const bool queued = writer.submit(storage::WriteJob{
        [](SQLite::Database& db) { db.exec(fixture_sql); },
        [&done](bool ok, const std::string& error) { done.set_value(ok ? std::string() : error); }});
    if (!queued) {
        throw std::runtime_error("the writer refused the fixture");
    }
    const std::string error = result.get();
    writer.stop();
    if (!error.empty()) {
        throw std::runtime_error("the fixture did not commit: " + error);
    }
}

} // namespace clicker::testing
