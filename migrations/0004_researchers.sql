-- 0004: researcher accounts, their sign-in sessions and every sign-in attempt.
-- Researchers are staff, not participants: nothing here links to research data.

CREATE TABLE researchers (
    name           TEXT    PRIMARY KEY CHECK (length(name) BETWEEN 1 AND 64),
    password_hash  TEXT    NOT NULL,                 -- libsodium crypto_pwhash_str (Argon2id, $argon2id$...)
    created_us     INTEGER NOT NULL
) STRICT;

-- Only a hash of the cookie's token is stored, so a copy of the database
-- does not let anyone sign in.
CREATE TABLE researcher_sessions (
    token_hash     TEXT    PRIMARY KEY,              -- hex BLAKE2b-256 of the cookie value
    researcher     TEXT    NOT NULL REFERENCES researchers (name),
    csrf_token     TEXT    NOT NULL,
    created_us     INTEGER NOT NULL,
    expires_us     INTEGER NOT NULL,
    ended_us       INTEGER                           -- set on sign-out
) STRICT;

CREATE TABLE researcher_sign_ins (
    attempt_id     INTEGER PRIMARY KEY,
    researcher     TEXT    NOT NULL,                 -- the name typed, which may not exist
    address        TEXT    NOT NULL,
    outcome        TEXT    NOT NULL CHECK (outcome IN ('signed_in', 'wrong_password', 'unknown_user', 'rate_limited')),
    at_us          INTEGER NOT NULL
) STRICT;
