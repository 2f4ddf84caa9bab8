-- 0006: practice phases (Raza et al., section 7.3; docs/STUDY_FORMAT.md,
-- "Practice phases"). Every move of direct-control practice and every answer
-- of feedback practice, keyed by the participant's phase attempt and the
-- page's sequence number (the idempotency key: a resend never makes a second
-- row). Cells are (x, y) of learner/sokoban/layout.hpp (y grows south).
-- The phase's pass is stored as usual in phase_results.

CREATE TABLE practice_moves (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL CHECK (phase_index >= 0),
    attempt         INTEGER NOT NULL CHECK (attempt >= 0),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),
    episode         INTEGER NOT NULL CHECK (episode >= 0),     -- from 0; a win or a loss ends one
    agent_x         INTEGER NOT NULL,                          -- the state before the move
    agent_y         INTEGER NOT NULL,
    box_x           INTEGER NOT NULL,
    box_y           INTEGER NOT NULL,
    action          TEXT    NOT NULL CHECK (action IN ('north', 'south', 'east', 'west')),
    next_agent_x    INTEGER NOT NULL,                          -- where the move led
    next_agent_y    INTEGER NOT NULL,
    next_box_x      INTEGER NOT NULL,
    next_box_y      INTEGER NOT NULL,
    result          TEXT    NOT NULL CHECK (result IN ('moved', 'blocked', 'win', 'loss')),
    wins            INTEGER NOT NULL CHECK (wins >= 0),        -- counts after this move
    losses          INTEGER NOT NULL CHECK (losses >= 0),
    input           TEXT    NOT NULL CHECK (input IN ('key', 'button')),
    client_time_ms  REAL    NOT NULL,                          -- the page's performance.now() at the press
    received_us     INTEGER NOT NULL,                          -- server time, us since the Unix epoch
    PRIMARY KEY (participant_id, phase_index, attempt, client_seq)
) STRICT, WITHOUT ROWID;

CREATE TABLE practice_answers (
    participant_id  TEXT    NOT NULL REFERENCES participants (participant_id),
    phase_index     INTEGER NOT NULL CHECK (phase_index >= 0),
    attempt         INTEGER NOT NULL CHECK (attempt >= 0),
    client_seq      INTEGER NOT NULL CHECK (client_seq >= 0),
    method          TEXT    NOT NULL CHECK (method IN ('sfra', 'sfaa')),
    position        INTEGER NOT NULL CHECK (position >= 0),    -- the item's place in the sequence
    cycle           INTEGER NOT NULL CHECK (cycle >= 0),       -- full passes through the sequence before it
    agent_x         INTEGER NOT NULL,                          -- the item's state
    agent_y         INTEGER NOT NULL,
    box_x           INTEGER NOT NULL,
    box_y           INTEGER NOT NULL,
    action          TEXT    NOT NULL,                          -- the action the item shows the agent take
    optimal_actions TEXT    NOT NULL,                          -- the ground truth: the state's optimal moves, comma-separated
    answer          TEXT    NOT NULL CHECK (answer IN ('reward', 'punish', 'north', 'south', 'east', 'west')),
    correct         INTEGER NOT NULL CHECK (correct IN (0, 1)),
    streak          INTEGER NOT NULL CHECK (streak >= 0),      -- consecutive correct answers after this one
    input           TEXT    NOT NULL CHECK (input IN ('key', 'button')),
    client_time_ms  REAL    NOT NULL,
    received_us     INTEGER NOT NULL,
    PRIMARY KEY (participant_id, phase_index, attempt, client_seq)
) STRICT, WITHOUT ROWID;
