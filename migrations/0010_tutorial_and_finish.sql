-- A tutorial's prompts as they were shown (docs/STUDY_FORMAT.md, "Tutorial
-- prompts"): which prompt started with which step, what it asked for, and
-- how it ended (done: the participant did what it asked; missed: its time
-- ran out or the participant pressed during a "stay silent" prompt; shown:
-- a prompt that asked for nothing in particular). NULL ended_*: still open
-- when the block ended.
CREATE TABLE training_tutorial_prompts (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    prompt_id       TEXT    NOT NULL,
    shown_step      INTEGER NOT NULL CHECK (shown_step >= 0),
    ask             TEXT    NOT NULL CHECK (ask IN ('none', 'reward', 'punish', 'nothing', 'finish')),
    shown_us        INTEGER NOT NULL,
    ended_step      INTEGER,
    outcome         TEXT    CHECK (outcome IN ('done', 'missed', 'shown')),
    ended_us        INTEGER,
    PRIMARY KEY (session_id, prompt_id),
    CHECK ((ended_step IS NULL) = (outcome IS NULL) AND (outcome IS NULL) = (ended_us IS NULL))
) STRICT, WITHOUT ROWID;

-- Every "Finish training" press: those before the block's minimum
-- (stop.finish_after) are refused (accepted 0) and the block goes on; the
-- accepted one ends it. client_seq shares the page's counter with presses.
CREATE TABLE training_finish_requests (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),
    shown_step      INTEGER NOT NULL CHECK (shown_step >= -1), -- the step on screen at the press
    steps_shown     INTEGER NOT NULL CHECK (steps_shown >= 0), -- steps the block had shown then
    active_ms       REAL    NOT NULL CHECK (active_ms >= 0),   -- stepping time then (pauses excluded)
    accepted        INTEGER NOT NULL CHECK (accepted IN (0, 1)),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, client_seq)
) STRICT, WITHOUT ROWID;
