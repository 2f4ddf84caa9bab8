-- Withdrawal and unlinking (docs/DATA.md, "Withdrawal"). A withdrawn
-- participant's rows are deleted from every table; what stays is that a
-- withdrawal happened: the study, when, the reason as the researcher typed
-- it, and who withdrew them. No participant id, panel id or data.
CREATE TABLE withdrawals (
    study           TEXT    NOT NULL,
    withdrawn_us    INTEGER NOT NULL,
    reason          TEXT    NOT NULL,
    withdrawn_by    TEXT    NOT NULL                   -- a researcher's name, or "cli" for clicker admin offline
) STRICT;

-- Each `clicker admin unlink-ids` run: how many panel ids it removed.
CREATE TABLE id_unlinks (
    study           TEXT    NOT NULL,
    unlinked_us     INTEGER NOT NULL,
    before_us       INTEGER,                           -- only participations finished before this; NULL: all
    removed         INTEGER NOT NULL CHECK (removed >= 0),
    forced          INTEGER NOT NULL CHECK (forced IN (0, 1)),
    unlinked_by     TEXT    NOT NULL
) STRICT;
