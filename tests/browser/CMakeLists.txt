# Browser tests: Debian chromium driven by playwright-core.
