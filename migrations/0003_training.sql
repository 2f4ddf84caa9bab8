-- 0003: live training sessions (issue 7). One row per block attempt; its
-- steps, every feedback press, render acknowledgements, clock samples and
-- pauses. A session's state is a pure function of its block, seed and these
-- rows, so it can be rebuilt after a restart by replaying training_steps.
-- Times: *_us are microseconds since the Unix epoch on the session's time
-- line (server steady clock anchored once); client_*_ms are the page's
-- performance.now().

CREATE TABLE training_sessions (
    session_id        TEXT    PRIMARY KEY,           -- random UUID
    participant_id    TEXT    NOT NULL,
    phase_index       INTEGER NOT NULL CHECK (phase_index >= 0),
    attempt           INTEGER NOT NULL CHECK (attempt >= 0),
    phase_type        TEXT    NOT NULL,
    block             TEXT    NOT NULL,              -- the resolved block JSON the session ran
    seed              INTEGER NOT NULL,
    protocol_version  INTEGER NOT NULL,
    created_us        INTEGER NOT NULL,
    ended_us          INTEGER,
    stop_reason       TEXT,                          -- finish_button, step_limit, time_limit, learned, verified, abandoned, ...
    passed            INTEGER CHECK (passed IN (0, 1)),
    summary           TEXT,                          -- JSON
    UNIQUE (participant_id, phase_index, attempt)
) STRICT;

CREATE TABLE training_steps (
    session_id        TEXT    NOT NULL REFERENCES training_sessions (session_id),
    step_index        INTEGER NOT NULL CHECK (step_index >= 0),
    state_before      TEXT    NOT NULL,              -- compact encoding of the state the action was chosen in
    action            TEXT    NOT NULL,
    state_after       TEXT    NOT NULL,              -- positions after the action, compact JSON
    entropy           REAL    NOT NULL CHECK (entropy >= 0.0 AND entropy <= 1.0),
    num_applicable    INTEGER NOT NULL,
    top_probabilities TEXT    NOT NULL,              -- JSON [[action, p], ...], highest first
    interval_ms       REAL    NOT NULL CHECK (interval_ms > 0),  -- T from the speed model
    scheduled_us      INTEGER NOT NULL,              -- when the step was due
    sent_us           INTEGER NOT NULL,              -- when it was handed to the connection
    closed_us         INTEGER NOT NULL,              -- when its feedback window closed
    paused_us         INTEGER NOT NULL DEFAULT 0,    -- pause time inside its window
    credited_value    INTEGER NOT NULL CHECK (credited_value IN (-1, 0, 1)), -- the last press in the window
    beliefs           TEXT,                          -- JSON: the task marginal after the update (goal_sabl)
    PRIMARY KEY (session_id, step_index)
) STRICT, WITHOUT ROWID;

CREATE TABLE training_feedback (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),  -- dedup key
    shown_step      INTEGER NOT NULL CHECK (shown_step >= -1), -- the step on screen at the press
    credited_step   INTEGER NOT NULL CHECK (credited_step >= 0), -- the window it fell in
    value           INTEGER NOT NULL CHECK (value IN (-1, 1)),
    input           TEXT    NOT NULL CHECK (input IN ('button', 'key')),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, client_seq)
) STRICT, WITHOUT ROWID;

CREATE INDEX training_feedback_by_step ON training_feedback (session_id, credited_step);

CREATE TABLE training_renders (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    step_index      INTEGER NOT NULL CHECK (step_index >= 0),
    frame_time_ms   REAL    NOT NULL,                -- requestAnimationFrame time of the drawing frame
    drawn_ms        REAL    NOT NULL,                -- performance.now() after drawing
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, step_index)
) STRICT, WITHOUT ROWID;

CREATE TABLE training_clock_samples (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    ping_id         INTEGER NOT NULL,
    sent_us         INTEGER NOT NULL,
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    rtt_us          INTEGER NOT NULL,
    offset_ms       REAL    NOT NULL,  -- client performance.now() minus the server time line (ms) at the midpoint
    PRIMARY KEY (session_id, ping_id)
) STRICT, WITHOUT ROWID;

CREATE TABLE training_pauses (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    started_us      INTEGER NOT NULL,
    ended_us        INTEGER NOT NULL,
    duration_us     INTEGER NOT NULL CHECK (duration_us >= 0),
    reason          TEXT    NOT NULL,                 -- hidden, blur, disconnected
    step_index      INTEGER NOT NULL,                 -- the step whose window was open
    PRIMARY KEY (session_id, started_us)
) STRICT, WITHOUT ROWID;
