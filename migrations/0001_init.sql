-- 0001: training sessions, the agent's steps and the participant's feedback presses.
-- Times: *_us columns are microseconds since the Unix epoch on the server's
-- time line (wall clock at session start + steady clock since then, so they
-- never jump); client_time_ms is the page's performance.now().

CREATE TABLE sessions (
    session_id        TEXT    PRIMARY KEY,          -- random UUID, the only key research data uses
    study             TEXT    NOT NULL,
    environment       TEXT    NOT NULL,
    seed              INTEGER NOT NULL,
    protocol_version  INTEGER NOT NULL,
    step_interval_ms  INTEGER NOT NULL CHECK (step_interval_ms > 0),
    created_us        INTEGER NOT NULL
) STRICT;

CREATE TABLE steps (
    session_id    TEXT    NOT NULL REFERENCES sessions (session_id),
    step_index    INTEGER NOT NULL CHECK (step_index >= 0),
    action        TEXT    NOT NULL,
    state         TEXT    NOT NULL,                 -- positions after the action, compact JSON
    scheduled_us  INTEGER NOT NULL,                 -- when the step was due
    sent_us       INTEGER NOT NULL,                 -- when the server handed it to the socket
    PRIMARY KEY (session_id, step_index)
) STRICT, WITHOUT ROWID;

CREATE TABLE feedback (
    session_id      TEXT    NOT NULL REFERENCES sessions (session_id),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0), -- the page's sequence number: dedup key
    step_index      INTEGER NOT NULL CHECK (step_index >= 0), -- the step the participant saw
    value           INTEGER NOT NULL CHECK (value IN (-1, 1)),
    input           TEXT    NOT NULL CHECK (input IN ('button', 'key')),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, client_seq)
) STRICT, WITHOUT ROWID;

CREATE INDEX feedback_by_step ON feedback (session_id, step_index);
