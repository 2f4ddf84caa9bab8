-- 0002: participants and the study flow. Research data is keyed by the
-- random participant UUID; platform ids live only in external_ids (delete
-- those rows once payments are settled). Times are *_us microseconds since
-- the Unix epoch.

CREATE TABLE participants (
    participant_id  TEXT    PRIMARY KEY,               -- random UUID
    token           TEXT    NOT NULL UNIQUE,           -- the page's opaque cookie value (random 128 bits)
    study           TEXT    NOT NULL,
    source          TEXT    NOT NULL CHECK (source IN ('prolific', 'panel', 'direct', 'mturk')),
    seed            INTEGER NOT NULL,                  -- every random choice of the flow derives from it
    status          TEXT    NOT NULL CHECK (status IN ('started', 'active', 'completed', 'screened_out',
                                                       'excluded', 'declined', 'abandoned')),
    cell            INTEGER,                           -- the design cell, set once at consent
    cell_label      TEXT,
    flow            TEXT,                              -- the resolved orders (JSON), set with the cell
    current_phase   INTEGER NOT NULL DEFAULT 0,
    attempt         INTEGER NOT NULL DEFAULT 0,        -- of the current phase (verification retries)
    created_us      INTEGER NOT NULL,
    assigned_us     INTEGER,
    last_active_us  INTEGER NOT NULL,
    finished_us     INTEGER
) STRICT;

CREATE INDEX participants_by_study ON participants (study, status);

-- One participation per external id per study: the UNIQUE key makes a
-- second concurrent start fail in the database, whatever the memory says.
CREATE TABLE external_ids (
    study           TEXT    NOT NULL,
    source          TEXT    NOT NULL,
    external_id     TEXT    NOT NULL,                  -- PROLIFIC_PID, workerId, panel id
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    study_ref       TEXT,                              -- STUDY_ID, hitId
    session_ref     TEXT,                              -- SESSION_ID, assignmentId
    return_to       TEXT,                              -- MTurk turkSubmitTo
    starts          INTEGER NOT NULL DEFAULT 1,        -- how many times the link was opened
    PRIMARY KEY (study, source, external_id)
) STRICT, WITHOUT ROWID;

CREATE TABLE consents (
    participant_id  TEXT    PRIMARY KEY REFERENCES participants (participant_id),
    version         TEXT    NOT NULL,
    agreed          INTEGER NOT NULL CHECK (agreed IN (0, 1)),
    answered_us     INTEGER NOT NULL
) STRICT;

-- One row per accepted phase submission (the idempotency record too).
CREATE TABLE phase_results (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL CHECK (phase_index >= 0),
    attempt         INTEGER NOT NULL DEFAULT 0,
    phase_id        TEXT    NOT NULL,
    phase_type      TEXT    NOT NULL,
    outcome         TEXT    NOT NULL,                  -- "next", "completed", "screened_out", "excluded", "declined", "retry"
    result          TEXT    NOT NULL,                  -- the validated submission or training summary (JSON)
    time_on_page_ms INTEGER,
    submitted_us    INTEGER NOT NULL,
    PRIMARY KEY (participant_id, phase_index, attempt)
) STRICT, WITHOUT ROWID;

CREATE TABLE survey_responses (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL,
    item_id         TEXT    NOT NULL,
    item_type       TEXT    NOT NULL,
    value           TEXT,                              -- JSON: a string, a number, a list; NULL if skipped
    other_text      TEXT,
    wording         TEXT    NOT NULL,                  -- the item's label as shown (wording version)
    attention_check INTEGER NOT NULL DEFAULT 0,
    attention_pass  INTEGER,
    PRIMARY KEY (participant_id, phase_index, item_id)
) STRICT, WITHOUT ROWID;

CREATE TABLE paste_events (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL,
    item_id         TEXT    NOT NULL,
    seq             INTEGER NOT NULL,
    client_time_ms  REAL    NOT NULL,
    length          INTEGER NOT NULL,
    PRIMARY KEY (participant_id, phase_index, item_id, seq)
) STRICT, WITHOUT ROWID;

-- Screening stores pass/fail and the answers, never a diagnosis.
CREATE TABLE screenings (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL,
    kind            TEXT    NOT NULL,
    passed          INTEGER NOT NULL CHECK (passed IN (0, 1)),
    plates          TEXT    NOT NULL,                  -- the generated plates (JSON), from the logged seed
    answers         TEXT    NOT NULL,
    PRIMARY KEY (participant_id, phase_index)
) STRICT, WITHOUT ROWID;

CREATE TABLE bonuses (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    rule_id         TEXT    NOT NULL,
    metric          TEXT    NOT NULL,
    value           REAL,
    threshold       REAL    NOT NULL,
    eligible        INTEGER NOT NULL CHECK (eligible IN (0, 1)),
    amount          TEXT    NOT NULL,
    currency        TEXT    NOT NULL,
    reason          TEXT    NOT NULL,
    evaluated_us    INTEGER NOT NULL,
    PRIMARY KEY (participant_id, rule_id)
) STRICT, WITHOUT ROWID;

CREATE TABLE flow_events (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    at_us           INTEGER NOT NULL,
    event           TEXT    NOT NULL,                  -- started, resumed, assigned, phase, abandoned, finished
    phase_index     INTEGER,
    detail          TEXT
) STRICT;

CREATE INDEX flow_events_by_participant ON flow_events (participant_id, at_us);
