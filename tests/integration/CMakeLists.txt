# Integration tests: a real clicker server on 127.0.0.1 and a real SQLite file.
