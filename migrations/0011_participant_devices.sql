-- What the consent page measured of each participant's device and browser
-- (web/js/flow/device_facts.js; docs/DATA.md), and whether the study's
-- requirements were checked and which were not met (a JSON list of their
-- study.json names; a participant with any ends before consent, screened out).
CREATE TABLE participant_devices (
    participant_id        TEXT    PRIMARY KEY REFERENCES participants (participant_id),
    recorded_us           INTEGER NOT NULL,
    user_agent            TEXT    NOT NULL,
    viewport_width        INTEGER NOT NULL CHECK (viewport_width >= 0),   -- CSS pixels (innerWidth)
    viewport_height       INTEGER NOT NULL CHECK (viewport_height >= 0),
    device_pixel_ratio    REAL    NOT NULL CHECK (device_pixel_ratio > 0),
    frame_interval_ms     REAL    CHECK (frame_interval_ms > 0),          -- median rAF interval; NULL: no frames
    frames_measured       INTEGER NOT NULL CHECK (frames_measured >= 0),
    primary_pointer       TEXT    NOT NULL CHECK (primary_pointer IN ('fine', 'coarse', 'none')),
    any_fine_pointer      INTEGER NOT NULL CHECK (any_fine_pointer IN (0, 1)),
    max_touch_points      INTEGER NOT NULL CHECK (max_touch_points >= 0),
    visibility_api        INTEGER NOT NULL CHECK (visibility_api IN (0, 1)),
    requirements_checked  INTEGER NOT NULL CHECK (requirements_checked IN (0, 1)),
    unmet                 TEXT    NOT NULL                                  -- JSON list, [] when all met
) STRICT, WITHOUT ROWID;
