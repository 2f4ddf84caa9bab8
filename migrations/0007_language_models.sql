-- 0007: every dog's command-language model after each of its blocks (issue
-- 8), with the prior the block started from and the task posterior it ended
-- with, so a run can be audited and a restart continues every dog's model.

CREATE TABLE language_models (
    participant_id  TEXT    NOT NULL,
    dog             TEXT    NOT NULL,                -- the block's task_prior.dog
    phase_index     INTEGER NOT NULL CHECK (phase_index >= 0),
    attempt         INTEGER NOT NULL CHECK (attempt >= 0),
    command         TEXT    NOT NULL,
    prior           TEXT    NOT NULL,                -- JSON {task: p}: the prior the block started from
    posterior       TEXT    NOT NULL,                -- JSON {task: p}: the learner's task posterior at the end
    model           TEXT    NOT NULL,                -- the model after learning (LanguageModel::serialise)
    at_us           INTEGER NOT NULL,
    PRIMARY KEY (participant_id, phase_index, attempt)
) STRICT;

CREATE INDEX language_models_by_dog ON language_models (participant_id, dog, at_us);
