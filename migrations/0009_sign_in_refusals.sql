-- 0009: refused researcher sign-in attempts (over the rate limit, or while
-- password checks were busy), counted in memory and written as one summary
-- row per window, so a flood of refusals costs no row per attempt. Attempts
-- that reach the password check are still one researcher_sign_ins row each.

CREATE TABLE researcher_sign_in_refusals (
    window_start_us      INTEGER PRIMARY KEY,
    window_end_us        INTEGER NOT NULL,
    refused              INTEGER NOT NULL CHECK (refused > 0),
    addresses            INTEGER NOT NULL,  -- distinct client addresses
    names                INTEGER NOT NULL,  -- distinct names typed
    top_address          TEXT    NOT NULL,  -- the address with the most refusals
    top_address_refused  INTEGER NOT NULL
) STRICT;
