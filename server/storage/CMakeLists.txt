# server/storage: SQLite: opening, migrations, the writer thread.
target_sources(clicker_server_core PRIVATE
  database.cpp
  migrations.cpp
  prepared_statement.cpp
  writer.cpp
)
