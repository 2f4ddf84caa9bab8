# server/storage: SQLite: opening, migrations, the writer thread.
target_sources(clicker_server_core PRIVATE
  database.cpp
  migrations.cpp
  writer.cpp
)
