# Server unit tests.
