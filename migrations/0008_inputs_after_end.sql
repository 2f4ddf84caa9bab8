-- Presses and suggestions that reach a training block after it stopped
-- taking input (after "Finish training", a step or time limit, or the end):
-- they belong to no step window, so they are neither in training_feedback
-- nor in training_suggestions and are not credited to the learner, but they
-- are kept, so no input a participant made is lost.
CREATE TABLE training_inputs_after_end (
    session_id      TEXT    NOT NULL REFERENCES training_sessions (session_id),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),  -- dedup key, shared with the credited inputs
    kind            TEXT    NOT NULL CHECK (kind IN ('feedback', 'suggestion')),
    shown_step      INTEGER NOT NULL CHECK (shown_step >= -1), -- the step on screen at the input
    value           INTEGER CHECK (value IN (-1, 1)),          -- feedback only
    action          TEXT,                                      -- suggestion only
    input           TEXT    NOT NULL CHECK (input IN ('button', 'key')),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (session_id, client_seq),
    CHECK ((kind = 'feedback') = (value IS NOT NULL) AND (kind = 'suggestion') = (action IS NOT NULL))
) STRICT, WITHOUT ROWID;
