# server/cli: command-line parsing.
target_sources(clicker_server_core PRIVATE
  command_line.cpp
)
