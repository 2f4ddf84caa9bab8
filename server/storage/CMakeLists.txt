# server/storage: SQLite: opening, migrations, the writer thread.
target_sources(clicker_server_core PRIVATE
  backup.cpp
  commit_latency.cpp
  database.cpp
  database_contents.cpp
  database_lock.cpp
  file_owner.cpp
  migrations.cpp
  prepared_statement.cpp
  writer.cpp
)
