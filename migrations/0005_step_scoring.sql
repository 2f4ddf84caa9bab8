-- 0005: every step and every press scored against the block's target task
-- (so exports and the dashboard read correctness instead of re-planning),
-- and action suggestions (SfAA: the trainer's arrow key names the action the
-- agent should take). NULL means "not known for this domain or learner".

ALTER TABLE training_steps ADD COLUMN optimal INTEGER CHECK (optimal IN (0, 1));      -- the action is optimal for the target task in state_before
ALTER TABLE training_feedback ADD COLUMN correct INTEGER CHECK (correct IN (0, 1));   -- reward on an optimal action or punishment on a non-optimal one

CREATE TABLE training_suggestions (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),    -- dedup key, the same counter as feedback
    shown_step      INTEGER NOT NULL CHECK (shown_step >= -1),   -- the step on screen at the press
    credited_step   INTEGER NOT NULL CHECK (credited_step >= 0), -- the step whose action it is compared with
    action          TEXT    NOT NULL,                            -- the suggested action
    matched         INTEGER NOT NULL CHECK (matched IN (0, 1)),  -- the agent took the suggested action
    correct         INTEGER CHECK (correct IN (0, 1)),           -- the suggested action is optimal for the target task
    input           TEXT    NOT NULL CHECK (input IN ('button', 'key')),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, client_seq)
) STRICT, WITHOUT ROWID;

CREATE INDEX training_suggestions_by_step ON training_suggestions (session_id, credited_step);
