-- Preview participants (docs/RUNNING_A_STUDY.md, "Preview"): a signed-in
-- researcher walks a chosen cell through the real pages and training. The
-- cell they chose; NULL for every real participant. Preview participants
-- never count in the cells' fill and are left out of exports unless
-- `clicker export --include-preview`.
ALTER TABLE participants ADD COLUMN preview_cell INTEGER CHECK (preview_cell >= 0);
